#include "hotbed/sim/checkpoint.h"

#include <algorithm>
#include <array>
#include <span>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "hotbed/io/disk_space.h"
#include "hotbed/io/hdf5_file.h"

namespace hotbed::sim {

namespace {

using io::Hdf5File;

// Eigen 4-vectors (quaternions) are stored as flat float64 datasets of 4 n values.
template <typename T>
auto as_storable(std::span<T> s) {
  if constexpr (std::is_same_v<std::remove_const_t<T>, Eigen::Vector4d>) {
    return std::span<const double>(s.data()->data(), s.size() * 4);
  } else {
    return std::span<const std::remove_const_t<T>>(s.data(), s.size());
  }
}

template <typename Store>
Status write_fields(Hdf5File& file, const std::string& group, Store& store) {
  Status status;
  store.for_each_field([&](std::string_view name, auto&& field) {
    if (!status.ok()) return;
    const std::string path = group + "/" + std::string(name);
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, Vec3Column>) {
      const std::vector<Vec3> vectors = field;  // stored n × 3, as before the columns
      status = file.write(path, std::span<const Vec3>(vectors));
    } else {
      status = file.write(path, as_storable(field));
    }
  });
  return status;
}

template <typename Store>
Status read_fields(const Hdf5File& file, const std::string& group, Store& store) {
  Status status;
  const auto read_span = [&](const std::string& path, auto span) {
    using Element = typename decltype(span)::element_type;
    if constexpr (std::is_same_v<Element, Eigen::Vector4d>) {
      auto data = file.read<double>(path);
      if (!data.ok()) {
        status = data.error();
        return;
      }
      if (data->size() != span.size() * 4) {
        status = Error{path + ": expected " + std::to_string(span.size() * 4) + " values, got " +
                       std::to_string(data->size())};
        return;
      }
      for (std::size_t k = 0; k < span.size(); ++k)
        span[k] = Eigen::Vector4d((*data)[4 * k], (*data)[4 * k + 1], (*data)[4 * k + 2],
                                  (*data)[4 * k + 3]);
    } else {
      auto data = file.read<Element>(path);
      if (!data.ok()) {
        status = data.error();
        return;
      }
      if (data->size() != span.size()) {
        status = Error{path + ": expected " + std::to_string(span.size()) + " values, got " +
                       std::to_string(data->size())};
        return;
      }
      std::copy(data->begin(), data->end(), span.begin());
    }
  };
  store.for_each_field([&](std::string_view name, auto&& field) {
    if (!status.ok()) return;
    const std::string path = group + "/" + std::string(name);
    // A field added after the checkpoint was written keeps the zeros the store was sized with.
    if constexpr (requires { Store::optional_field(name); })
      if (Store::optional_field(name) && !file.exists(path)) return;
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field)>, Vec3Column>) {
      std::vector<Vec3> vectors(field.size());
      read_span(path, std::span<Vec3>(vectors));
      if (status.ok()) field.assign(std::span<const Vec3>(vectors));
    } else {
      read_span(path, field);
    }
  });
  return status;
}

// The gas field, when the case has gas (the frozen drag is in the particle store).
Status write_gas(Hdf5File& f, const SimulationState& state) {
  const gas::GasField& g = state.gas;
  if (g.pressure.empty()) return {};
  const auto doubles = [](const std::vector<double>& v) { return std::span<const double>(v); };
  for (const Status& s :
       {f.write("/gas/u", doubles(g.u)), f.write("/gas/v", doubles(g.v)),
        f.write("/gas/w", doubles(g.w)), f.write("/gas/pressure", doubles(g.pressure)),
        f.write("/gas/voidage", doubles(g.voidage)),
        f.write("/gas/voidage_old", doubles(g.voidage_old)),
        f.write("/gas/temperature", doubles(g.temperature))})
    if (!s.ok()) return s;
  for (const Status& s : {f.set_attribute("/gas", "nx", static_cast<std::int64_t>(g.grid.nx)),
                          f.set_attribute("/gas", "ny", static_cast<std::int64_t>(g.grid.ny)),
                          f.set_attribute("/gas", "nz", static_cast<std::int64_t>(g.grid.nz))})
    if (!s.ok()) return s;
  return {};
}

// Reads what write_gas() wrote into state.gas (whose grid the caller checks against the case);
// a checkpoint without /gas leaves it empty.
Status read_gas(const Hdf5File& f, SimulationState& state) {
  if (!f.exists("/gas/pressure")) return {};
  gas::GasField& g = state.gas;
  std::vector<double>* targets[] = {&g.u,       &g.w,           &g.pressure,
                                    &g.voidage, &g.voidage_old, &g.temperature};
  const char* names[] = {"u", "w", "pressure", "voidage", "voidage_old", "temperature"};
  for (int k = 0; k < 6; ++k) {
    auto data = f.read<double>(std::string("/gas/") + names[k]);
    if (!data.ok()) return data.error();
    *targets[k] = std::move(*data);
  }
  auto nx = f.read_attribute<std::int64_t>("/gas", "nx");
  auto nz = f.read_attribute<std::int64_t>("/gas", "nz");
  for (const Error* e : {nx.ok() ? nullptr : &nx.error(), nz.ok() ? nullptr : &nz.error()})
    if (e) return *e;
  g.grid.nx = static_cast<int>(*nx);
  g.grid.nz = static_cast<int>(*nz);
  // Checkpoints written before the grid had a y dimension hold neither ny nor v: one cell
  // thick, v = 0 on its plates.
  g.grid.ny = 1;
  if (f.has_attribute("/gas", "ny")) {
    auto ny = f.read_attribute<std::int64_t>("/gas", "ny");
    if (!ny.ok()) return ny.error();
    g.grid.ny = static_cast<int>(*ny);
  }
  if (f.exists("/gas/v")) {
    auto v = f.read<double>("/gas/v");
    if (!v.ok()) return v.error();
    g.v = std::move(*v);
  } else {
    g.v.assign(static_cast<std::size_t>(g.grid.nx) * 2 * g.grid.nz, 0.0);
  }
  return {};
}

// The spheres that left through the top, as columns under /elutriated/.
Status write_elutriated(Hdf5File& f, const std::vector<particles::ElutriatedSphere>& spheres) {
  const auto [id, material, time, mass, temperature] = particles::elutriated_columns(spheres);
  for (const Status& s : {f.write("/elutriated/id", std::span<const std::int32_t>(id)),
                          f.write("/elutriated/material", std::span<const std::int32_t>(material)),
                          f.write("/elutriated/time", std::span<const double>(time)),
                          f.write("/elutriated/mass", std::span<const double>(mass)),
                          f.write("/elutriated/temperature", std::span<const double>(temperature))})
    if (!s.ok()) return s;
  return {};
}

// A checkpoint written before spheres could leave has no /elutriated/: none left.
Result<std::vector<particles::ElutriatedSphere>> read_elutriated(const Hdf5File& f) {
  std::vector<particles::ElutriatedSphere> spheres;
  auto present = f.children("/");
  if (!present.ok()) return present.error();
  if (std::find(present->begin(), present->end(), "elutriated") == present->end()) return spheres;
  auto id = f.read<std::int32_t>("/elutriated/id");
  auto material = f.read<std::int32_t>("/elutriated/material");
  auto time = f.read<double>("/elutriated/time");
  auto mass = f.read<double>("/elutriated/mass");
  auto temperature = f.read<double>("/elutriated/temperature");
  for (const Error* e :
       {id.ok() ? nullptr : &id.error(), material.ok() ? nullptr : &material.error(),
        time.ok() ? nullptr : &time.error(), mass.ok() ? nullptr : &mass.error(),
        temperature.ok() ? nullptr : &temperature.error()})
    if (e) return *e;
  const std::size_t n = id->size();
  if (material->size() != n || time->size() != n || mass->size() != n || temperature->size() != n)
    return Error{"/elutriated: columns differ in length"};
  for (std::size_t k = 0; k < n; ++k)
    spheres.push_back({(*id)[k], (*time)[k], (*mass)[k], (*temperature)[k], (*material)[k]});
  return spheres;
}

Result<std::size_t> length_of(const Hdf5File& file, const std::string& path) {
  auto dims = file.dimensions(path);
  if (!dims.ok()) return dims.error();
  return dims->empty() ? std::size_t{0} : static_cast<std::size_t>((*dims)[0]);
}

// Checkpoints written before the pressure window existed resume with an empty one, which
// fills again in kSpreadWindow.
Status read_pressure_window(const Hdf5File& f, stats::PressureWindow& w) {
  w = {};
  if (!f.exists("/pressure_window/time")) return {};
  auto time = f.read<double>("/pressure_window/time");
  auto ratio = f.read<double>("/pressure_window/ratio");
  auto since = f.read_attribute<double>("/", "pressure_window_since");
  for (const Error* e : {time.ok() ? nullptr : &time.error(), ratio.ok() ? nullptr : &ratio.error(),
                         since.ok() ? nullptr : &since.error()})
    if (e) return *e;
  if (time->size() != ratio->size())
    return Error{"inconsistent checkpoint (pressure window: " + std::to_string(time->size()) +
                 " times, " + std::to_string(ratio->size()) + " ratios)"};
  w.time = std::move(*time);
  w.ratio = std::move(*ratio);
  w.since = *since;
  return {};
}

// Checkpoints written before the forecast existed resume with an empty fit, which gathers
// again from the next frame (docs/model.md §22).
Status read_forecast_fit(const Hdf5File& f, stats::ForecastFit& fit) {
  fit = {};
  if (!f.exists("/forecast_fit")) return {};
  auto values = f.read<double>("/forecast_fit");
  if (!values.ok()) return values.error();
  if (values->size() != stats::ForecastFit::kStateSize)
    return Error{"inconsistent checkpoint (forecast fit: " + std::to_string(values->size()) +
                 " values, " + std::to_string(stats::ForecastFit::kStateSize) + " expected)"};
  std::array<double, stats::ForecastFit::kStateSize> a{};
  std::copy(values->begin(), values->end(), a.begin());
  fit = stats::ForecastFit::from_array(a);
  return {};
}

}  // namespace

Status write_checkpoint(const std::filesystem::path& path, SimulationState& state,
                        const CheckpointInfo& info) {
  const std::filesystem::path partial = path.string() + ".partial";
  // Per sphere: its fields, wall history and about ten list entries with their history.
  const std::uintmax_t bytes = 2 * (state.particles.size() * 1200 + state.gas.voidage.size() * 64);
  if (Status s = io::check_disk_space(path.parent_path().empty() ? "." : path.parent_path(), bytes,
                                      "a checkpoint");
      !s.ok())
    return s;
  {
    auto file = Hdf5File::create(partial);
    if (!file.ok()) return file.error();
    Hdf5File& f = *file;
    for (const Status& s :
         {f.set_attribute("/", "hotbed_version", std::string_view(HOTBED_VERSION)),
          f.set_attribute("/", "case_json", std::string_view(info.case_json)),
          f.set_attribute("/", "threads", static_cast<std::int64_t>(info.threads)),
          f.set_attribute("/", "step", state.step), f.set_attribute("/", "time", state.time),
          f.set_attribute("/", "frames_written", state.frames_written),
          f.set_attribute("/", "snapshots_written", state.snapshots_written),
          f.set_attribute("/", "pressure_samples_written", state.pressure_samples_written),
          f.set_attribute("/", "merge_energy_loss", state.merge_energy_loss),
          f.set_attribute("/", "sintered_pairs", state.sintered_pairs),
          f.set_attribute("/", "alarm_armed", static_cast<std::int64_t>(state.alarm_armed)),
          f.set_attribute("/", "pressure_window_since", state.pressure_window.since),
          f.set_attribute("/", "energy_inflow_j", state.energy_ledger.inflow_j),
          f.set_attribute("/", "energy_outflow_j", state.energy_ledger.outflow_j),
          f.set_attribute("/", "energy_to_particles_j", state.energy_ledger.to_particles_j),
          f.set_attribute("/", "gas_enthalpy_start_j", state.gas_enthalpy_start),
          f.set_attribute("/", "particle_enthalpy_start_j", state.particle_enthalpy_start)})
      if (!s.ok()) return s;
    for (const Status& s :
         {write_fields(f, "/particles", state.particles), write_fields(f, "/bodies", state.bodies),
          write_fields(f, "/pairs", state.pairs),
          f.write("/neighbors/offsets", std::span<const std::int64_t>(state.neighbors.offsets())),
          f.write("/neighbors/neighbors",
                  std::span<const std::int32_t>(state.neighbors.neighbors())),
          f.write("/neighbors/positions_at_build",
                  std::span<const Vec3>(state.neighbors.positions_at_build().to_vectors())),
          f.write("/walls/shear", std::span<const Vec3>(state.walls.shear_by_sphere())),
          f.write("/walls/touching",
                  std::span<const std::uint8_t>(state.walls.touching_by_sphere())),
          f.write("/pending/ended_contact_times",
                  std::span<const double>(state.ended_contact_times)),
          f.write("/pending/judged_repulsion", std::span<const double>(state.judged_repulsion)),
          f.write("/pressure_window/time", std::span<const double>(state.pressure_window.time)),
          f.write("/pressure_window/ratio", std::span<const double>(state.pressure_window.ratio)),
          f.write("/forecast_fit", std::span<const double>(state.forecast_fit.to_array())),
          write_elutriated(f, state.elutriated), write_gas(f, state)})
      if (!s.ok()) return s;
    if (Status s = f.close(); !s.ok()) return s;
  }
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec)
    return Error{"cannot move checkpoint into place at " + path.string() + ": " + ec.message()};
  return {};
}

Result<std::string> checkpoint_case_json(const std::filesystem::path& path) {
  auto file = Hdf5File::open(path);
  if (!file.ok()) return file.error();
  return file->read_attribute<std::string>("/", "case_json");
}

Result<std::string> checkpoint_version(const std::filesystem::path& path) {
  auto file = Hdf5File::open(path);
  if (!file.ok()) return file.error();
  return file->read_attribute<std::string>("/", "hotbed_version");
}

Result<CheckpointInfo> read_checkpoint(const std::filesystem::path& path, SimulationState& state) {
  auto file = Hdf5File::open(path);
  if (!file.ok()) return file.error();
  const Hdf5File& f = *file;
  CheckpointInfo info;
  auto case_json = f.read_attribute<std::string>("/", "case_json");
  auto threads = f.read_attribute<std::int64_t>("/", "threads");
  auto step = f.read_attribute<std::int64_t>("/", "step");
  auto time = f.read_attribute<double>("/", "time");
  auto frames = f.read_attribute<std::int64_t>("/", "frames_written");
  auto snapshots = f.read_attribute<std::int64_t>("/", "snapshots_written");
  auto merge_loss = f.read_attribute<double>("/", "merge_energy_loss");
  auto sintered = f.read_attribute<std::int64_t>("/", "sintered_pairs");
  for (const Error* e :
       {case_json.ok() ? nullptr : &case_json.error(), threads.ok() ? nullptr : &threads.error(),
        step.ok() ? nullptr : &step.error(), time.ok() ? nullptr : &time.error(),
        frames.ok() ? nullptr : &frames.error(), snapshots.ok() ? nullptr : &snapshots.error(),
        merge_loss.ok() ? nullptr : &merge_loss.error(),
        sintered.ok() ? nullptr : &sintered.error()})
    if (e) return *e;
  info.case_json = *case_json;
  info.threads = static_cast<int>(*threads);
  state.step = *step;
  state.time = *time;
  state.frames_written = *frames;
  state.snapshots_written = *snapshots;
  // Checkpoints of a version without the ΔP samples have none written.
  if (f.has_attribute("/", "pressure_samples_written")) {
    auto samples = f.read_attribute<std::int64_t>("/", "pressure_samples_written");
    if (!samples.ok()) return samples.error();
    state.pressure_samples_written = *samples;
  }
  state.merge_energy_loss = *merge_loss;
  state.sintered_pairs = *sintered;
  auto armed = f.read_attribute<std::int64_t>("/", "alarm_armed");
  if (!armed.ok()) return armed.error();
  state.alarm_armed = *armed != 0;
  for (auto [name, target] :
       {std::pair{"energy_inflow_j", &state.energy_ledger.inflow_j},
        std::pair{"energy_outflow_j", &state.energy_ledger.outflow_j},
        std::pair{"energy_to_particles_j", &state.energy_ledger.to_particles_j},
        std::pair{"gas_enthalpy_start_j", &state.gas_enthalpy_start},
        std::pair{"particle_enthalpy_start_j", &state.particle_enthalpy_start}}) {
    auto value = f.read_attribute<double>("/", name);
    if (!value.ok()) return value.error();
    *target = *value;
  }

  auto n = length_of(f, "/particles/radius");
  auto n_bodies = length_of(f, "/bodies/mass");
  auto n_members = length_of(f, "/bodies/member_particle");
  auto n_pairs = length_of(f, "/pairs/touching");
  for (const auto* r : {&n, &n_bodies, &n_members, &n_pairs})
    if (!r->ok()) return r->error();
  state.particles.resize(*n);
  state.bodies.resize(*n_bodies, *n_members);
  state.pairs.reset(*n_pairs);
  for (const Status& s :
       {read_fields(f, "/particles", state.particles), read_fields(f, "/bodies", state.bodies),
        read_fields(f, "/pairs", state.pairs)})
    if (!s.ok()) return s.error();

  auto offsets = f.read<std::int64_t>("/neighbors/offsets");
  auto neighbors = f.read<std::int32_t>("/neighbors/neighbors");
  auto x_build = f.read<Vec3>("/neighbors/positions_at_build");
  auto wall_shear = f.read<Vec3>("/walls/shear");
  auto wall_touching = f.read<std::uint8_t>("/walls/touching");
  for (const Error* e :
       {offsets.ok() ? nullptr : &offsets.error(), neighbors.ok() ? nullptr : &neighbors.error(),
        x_build.ok() ? nullptr : &x_build.error(), wall_shear.ok() ? nullptr : &wall_shear.error(),
        wall_touching.ok() ? nullptr : &wall_touching.error()})
    if (e) return *e;
  state.neighbors.offsets() = std::move(*offsets);
  state.neighbors.neighbors() = std::move(*neighbors);
  state.neighbors.positions_at_build().assign(std::span<const Vec3>(*x_build));
  if (state.neighbors.offsets().size() != *n + 1 ||
      static_cast<std::size_t>(state.neighbors.entries()) != *n_pairs ||
      wall_shear->size() != *n * contact::kWallSlots || wall_touching->size() != wall_shear->size())
    return Error{path.string() + ": inconsistent checkpoint (list, history and particles differ)"};
  state.walls.assign_by_sphere(*wall_shear, *wall_touching);
  if (Status s = state.bodies.check(state.particles); !s.ok()) return s.error();
  if (Status s = read_gas(f, state); !s.ok()) return s.error();
  for (auto [name, target] : {std::pair{"/pending/ended_contact_times", &state.ended_contact_times},
                              std::pair{"/pending/judged_repulsion", &state.judged_repulsion}}) {
    auto values = f.read<double>(name);
    if (!values.ok()) return values.error();
    *target = std::move(*values);
  }
  if (Status s = read_pressure_window(f, state.pressure_window); !s.ok()) return s.error();
  if (Status s = read_forecast_fit(f, state.forecast_fit); !s.ok()) return s.error();
  auto elutriated = read_elutriated(f);
  if (!elutriated.ok()) return elutriated.error();
  state.elutriated = std::move(*elutriated);
  return info;
}

}  // namespace hotbed::sim
