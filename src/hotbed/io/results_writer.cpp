#include "hotbed/io/results_writer.h"

#include <algorithm>
#include <charconv>
#include <iterator>
#include <set>
#include <system_error>
#include <utility>

#include "hotbed/io/disk_space.h"

namespace hotbed::io {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxSnapshotIndex = 999999;  // six digits in /snapshots/NNNNNN
constexpr const char* kColumnTypeNames[] = {"float64", "int64"};

// A dataset or group name must be one HDF5 link name.
bool valid_name(std::string_view name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos;
}

// Runs each step in order and stops at the first failure.
template <typename... Steps>
Status in_order(Steps&&... steps) {
  Status result;
  ((result.ok() ? (void)(result = steps()) : (void)0), ...);
  return result;
}

// Appends every column of `row`, in the row's order.
Status append_columns(Hdf5File& file, const TimeseriesRow& row) {
  for (const auto& column : row.columns) {
    const std::string path = "/timeseries/" + column.name;
    const Status written =
        std::visit([&](auto value) { return file.append(path, value); }, column.value);
    if (!written.ok()) return written;
  }
  return {};
}

}  // namespace

ResultsWriter::ResultsWriter(std::filesystem::path dir, Hdf5File file)
    : dir_(std::move(dir)), file_(std::move(file)) {}

Result<ResultsWriter> ResultsWriter::create(const std::filesystem::path& dir, const RunInfo& info) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create results directory: " + ec.message(), {}};
  // An index left by an earlier run would point into the file about to be replaced.
  fs::remove(dir / kXdmfName, ec);
  if (ec) {
    return Error{(dir / kXdmfName).string() + ": cannot remove stale index: " + ec.message(), {}};
  }

  auto file = Hdf5File::create(dir / kResultsName);
  if (!file.ok()) return file.error();
  ResultsWriter writer(dir, std::move(file.value()));
  Hdf5File& h5 = writer.file_;
  const std::string version = info.hotbed_version.empty() ? HOTBED_VERSION : info.hotbed_version;
  const Status started = in_order(
      [&] { return h5.set_attribute("/", "hotbed_version", version); },
      [&] { return h5.set_attribute("/", "case_json", info.case_json); },
      [&] { return h5.set_attribute("/", "seed", info.seed); },
      [&] { return h5.set_attribute("/", "threads", info.threads); },
      [&] { return h5.set_attribute("/", "status", "RUNNING"); },
      [&] {
        return info.start_state.empty() ? Status{}
                                        : h5.set_attribute("/", "start_state", info.start_state);
      },
      [&] { return h5.create_group("/timeseries"); },
      [&] { return h5.create_group("/distributions"); },
      [&] { return h5.create_group("/profiles"); }, [&] { return h5.create_group("/snapshots"); },
      [&] { return h5.flush(); });
  if (!started.ok()) return started.error();
  return writer;
}

Result<ResultsWriter> ResultsWriter::resume(const std::filesystem::path& dir, std::int64_t frames,
                                            std::int64_t snapshots, std::int64_t pressure_samples) {
  if (frames < 0 || snapshots < 0 || pressure_samples < 0) {
    return Error{(dir / kResultsName).string() + ": cannot resume at " + std::to_string(frames) +
                     " frames and " + std::to_string(snapshots) + " snapshots",
                 {}};
  }
  auto file = Hdf5File::open(dir / kResultsName, Access::kReadWrite);
  if (!file.ok()) return file.error();
  ResultsWriter writer(dir, std::move(file.value()));
  if (Status s = writer.reload(frames, snapshots, pressure_samples); !s.ok()) return s.error();
  return writer;
}

// Rebuilds the in-memory state from the file and drops what was written after the checkpoint.
Status ResultsWriter::reload(std::int64_t frames, std::int64_t snapshots,
                             std::int64_t pressure_samples) {
  const auto rows = static_cast<std::uint64_t>(frames);
  // Cuts the extendable dataset at `path` back to `rows` rows.
  const auto cut = [&](const std::string& path) -> Status {
    auto dims = file_.dimensions(path);
    if (!dims.ok()) return dims.error();
    if (dims->empty() || (*dims)[0] < rows) {
      return error(path, "holds " + std::to_string(dims->empty() ? 0 : (*dims)[0]) +
                             " frames, the checkpoint expects " + std::to_string(rows));
    }
    return file_.truncate(path, rows);
  };

  for (const char* group : {"/timeseries", "/distributions", "/profiles", "/snapshots"}) {
    if (Status s = file_.create_group(group); !s.ok()) return s;
  }
  auto names = file_.children("/timeseries");
  if (!names.ok()) return names.error();
  for (const auto& name : *names) {
    const std::string path = "/timeseries/" + name;
    auto type = file_.element_type(path);
    if (!type.ok()) return type.error();
    const auto known = std::find(std::begin(kColumnTypeNames), std::end(kColumnTypeNames), *type);
    if (known == std::end(kColumnTypeNames)) return error(path, "unexpected type " + *type);
    if (Status s = cut(path); !s.ok()) return s;
    columns_.push_back({name, static_cast<std::size_t>(known - std::begin(kColumnTypeNames))});
  }
  timeseries_rows_ = rows;

  names = file_.children("/distributions");
  if (!names.ok()) return names.error();
  for (const auto& name : *names) {
    const std::string group = "/distributions/" + name;
    auto edges = file_.read<double>(group + "/bin_edges");
    if (!edges.ok()) return edges.error();
    bin_edges_.emplace(name, std::move(*edges));
    if (Status s = cut(group + "/counts"); !s.ok()) return s;
  }

  names = file_.children("/profiles");
  if (!names.ok()) return names.error();
  for (const auto& name : *names) {
    if (name == "z") {
      auto z = file_.read<double>("/profiles/z");
      if (!z.ok()) return z.error();
      profile_z_ = std::move(*z);
    } else if (Status s = cut("/profiles/" + name); !s.ok()) {
      return s;
    }
  }

  // The ΔP samples taken up to the checkpoint; none in a file of a version without them.
  for (const char* path : {"/pressure_signal/time", "/pressure_signal/pressure_drop"}) {
    if (!file_.exists(path)) {
      if (pressure_samples > 0) return error(path, "is missing; the checkpoint expects samples");
      continue;
    }
    auto dims = file_.dimensions(path);
    if (!dims.ok()) return dims.error();
    const auto kept = static_cast<std::uint64_t>(pressure_samples);
    if (dims->empty() || (*dims)[0] < kept)
      return error(path, "holds fewer samples than the checkpoint's " + std::to_string(kept));
    if (Status s = file_.truncate(path, kept); !s.ok()) return s;
  }

  names = file_.children("/snapshots");
  if (!names.ok()) return names.error();
  for (const auto& name : *names) {
    const std::string group = "/snapshots/" + name;
    int index = -1;
    const auto parsed = std::from_chars(name.data(), name.data() + name.size(), index);
    if (parsed.ec != std::errc() || parsed.ptr != name.data() + name.size() || index < 0) {
      return error(group, "is not a snapshot number");
    }
    if (index >= snapshots) {
      if (Status s = file_.remove(group); !s.ok()) return s;
      continue;
    }
    auto time = file_.read_attribute<double>(group, "time");
    if (!time.ok()) return time.error();
    auto dims = file_.dimensions(group + "/position");
    if (!dims.ok()) return dims.error();
    XdmfGasGrid gas;
    if (file_.exists(group + "/gas/voidage")) {
      auto nx = file_.read_attribute<std::int64_t>(group + "/gas", "nx");
      auto nz = file_.read_attribute<std::int64_t>(group + "/gas", "nz");
      // Files written before the grid had a y dimension lack ny: one cell thick.
      const bool has_ny = file_.has_attribute(group + "/gas", "ny");
      auto ny = has_ny ? file_.read_attribute<std::int64_t>(group + "/gas", "ny")
                       : Result<std::int64_t>(std::int64_t{1});
      auto width = file_.read_attribute<double>(group + "/gas", "width");
      auto thickness = file_.read_attribute<double>(group + "/gas", "thickness");
      auto height = file_.read_attribute<double>(group + "/gas", "height");
      if (!nx.ok() || !ny.ok() || !nz.ok() || !width.ok() || !thickness.ok() || !height.ok())
        return error(group + "/gas",
                     "lacks its grid attributes (nx, ny, nz, width, thickness, height)");
      gas = {static_cast<int>(*nx), static_cast<int>(*nz), *width, *thickness, *height,
             static_cast<int>(*ny)};
    }
    snapshots_[index] = XdmfSnapshot{index, *time, dims->empty() ? 0 : (*dims)[0], gas};
  }

  return in_order([&] { return file_.set_attribute("/", "status", "RUNNING"); },
                  [&] { return file_.flush(); }, [&] { return write_xdmf(); });
}

Status ResultsWriter::write_xdmf() const {
  std::vector<XdmfSnapshot> listed;
  listed.reserve(snapshots_.size());
  for (const auto& entry : snapshots_) listed.push_back(entry.second);
  return write_text_atomically(xdmf_path(), results_xdmf(listed, kResultsName));
}

Error ResultsWriter::error(std::string_view path, std::string_view message) const {
  return Error{results_path().string() + ":" + std::string(path) + ": " + std::string(message), {}};
}

Status ResultsWriter::check_open() const {
  if (!file_.is_open()) return error("/", "results are finished or closed");
  return {};
}

Status ResultsWriter::check_timeseries_row(const TimeseriesRow& row) const {
  const std::string where = "row " + std::to_string(timeseries_rows_) + ": ";
  if (row.columns.empty()) return error("/timeseries", where + "a row needs columns");
  std::set<std::string_view> seen;
  for (const auto& column : row.columns) {
    if (!valid_name(column.name)) {
      return error("/timeseries", where + "column name '" + column.name + "' is not valid");
    }
    if (!seen.insert(column.name).second) {
      return error("/timeseries", where + "column '" + column.name + "' appears twice");
    }
  }
  if (columns_.empty()) return {};

  for (const auto& column : row.columns) {
    const auto known = std::find_if(columns_.begin(), columns_.end(),
                                    [&](const ColumnSpec& c) { return c.name == column.name; });
    if (known == columns_.end()) {
      return error("/timeseries/" + column.name,
                   where + "column '" + column.name + "' is not among the first row's columns");
    }
    if (known->type != column.value.index()) {
      return error("/timeseries/" + column.name,
                   where + "column '" + column.name + "' is " + kColumnTypeNames[known->type] +
                       " in earlier rows, got " + kColumnTypeNames[column.value.index()]);
    }
  }
  for (const auto& spec : columns_) {
    if (!seen.contains(spec.name)) {
      return error("/timeseries/" + spec.name, where + "column '" + spec.name + "' is missing");
    }
  }
  return {};
}

Status ResultsWriter::append_timeseries(const TimeseriesRow& row) {
  if (Status s = check_disk_space(dir_, 64 << 10, "a stats frame"); !s.ok()) return s;
  if (Status s = check_open(); !s.ok()) return s;
  if (Status s = check_timeseries_row(row); !s.ok()) return s;
  if (Status s = append_columns(file_, row); !s.ok()) return s;
  if (columns_.empty()) {
    for (const auto& column : row.columns) columns_.push_back({column.name, column.value.index()});
  }
  ++timeseries_rows_;
  return file_.flush();
}

Status ResultsWriter::append_pressure_samples(std::span<const double> time,
                                              std::span<const double> pressure_drop) {
  if (Status s = check_open(); !s.ok()) return s;
  if (time.size() != pressure_drop.size())
    return error("/pressure_signal", "needs one time per pressure sample: got " +
                                         std::to_string(time.size()) + " times for " +
                                         std::to_string(pressure_drop.size()) + " samples");
  if (!file_.exists("/pressure_signal"))
    if (Status s = file_.create_group("/pressure_signal"); !s.ok()) return s;
  for (std::size_t n = 0; n < time.size(); ++n) {
    if (Status s = file_.append("/pressure_signal/time", time[n]); !s.ok()) return s;
    if (Status s = file_.append("/pressure_signal/pressure_drop", pressure_drop[n]); !s.ok())
      return s;
  }
  // On disk before a checkpoint counts them.
  return file_.flush();
}

Status ResultsWriter::append_distribution(std::string_view name, std::span<const double> bin_edges,
                                          std::span<const std::int64_t> counts) {
  if (Status s = check_open(); !s.ok()) return s;
  const std::string group = "/distributions/" + std::string(name);
  if (!valid_name(name)) return error(group, "distribution name is not valid");
  if (counts.empty() || bin_edges.size() != counts.size() + 1) {
    return error(group, "bin_edges needs bins + 1 values: got " + std::to_string(bin_edges.size()) +
                            " edges for " + std::to_string(counts.size()) + " bins");
  }
  const auto known = bin_edges_.find(name);
  if (known == bin_edges_.end()) {
    if (Status s = file_.write(group + "/bin_edges", bin_edges); !s.ok()) return s;
    bin_edges_.emplace(std::string(name), std::vector<double>(bin_edges.begin(), bin_edges.end()));
  } else if (!std::equal(bin_edges.begin(), bin_edges.end(), known->second.begin(),
                         known->second.end())) {
    return error(group + "/bin_edges", "bin edges differ from those of the first frame");
  }
  if (Status s = file_.append_row(group + "/counts", counts); !s.ok()) return s;
  return file_.flush();
}

Status ResultsWriter::append_profile(std::string_view name, std::span<const double> z,
                                     std::span<const double> values) {
  if (Status s = check_open(); !s.ok()) return s;
  const std::string path = "/profiles/" + std::string(name);
  if (!valid_name(name) || name == "z") return error(path, "profile name is not valid");
  if (z.empty() || values.size() != z.size()) {
    return error(path, "a profile needs one value per cell centre: got " +
                           std::to_string(values.size()) + " values for " +
                           std::to_string(z.size()) + " centres");
  }
  if (profile_z_.empty()) {
    if (Status s = file_.write("/profiles/z", z); !s.ok()) return s;
    profile_z_.assign(z.begin(), z.end());
  } else if (!std::equal(z.begin(), z.end(), profile_z_.begin(), profile_z_.end())) {
    return error("/profiles/z", "cell centres differ from those of the first profile");
  }
  if (Status s = file_.append_row(path, values); !s.ok()) return s;
  return file_.flush();
}

Status ResultsWriter::write_snapshot(int index, double time_s,
                                     const particles::ParticleStore& particles) {
  // The file holds whole vectors per sphere (n × 3), the store one array per component.
  const std::vector<Vec3> position = particles.position, velocity = particles.velocity;
  return write_snapshot(
      index, time_s,
      SnapshotData{position, velocity, particles.radius, particles.temperature, particles.body});
}

Status ResultsWriter::write_snapshot(int index, double time_s, const SnapshotData& data) {
  if (Status s = check_open(); !s.ok()) return s;
  if (index < 0 || index > kMaxSnapshotIndex) {
    return error("/snapshots",
                 "snapshot index must be in [0, 999999], got " + std::to_string(index));
  }
  // 13 doubles and an int or two per sphere, and the gas fields (doubled for HDF5's overhead).
  const std::uintmax_t bytes =
      2 * (data.position.size() * 120 + (data.gas ? data.gas->grid.cells() * 64 : 0));
  if (Status s = check_disk_space(dir_, bytes, "a snapshot"); !s.ok()) return s;
  const std::string group = snapshot_group(index);
  const std::size_t n = data.position.size();
  if (data.velocity.size() != n || data.radius.size() != n || data.temperature.size() != n ||
      data.body.size() != n || (!data.id.empty() && data.id.size() != n)) {
    return error(group, "particle fields differ in length (position " + std::to_string(n) +
                            ", velocity " + std::to_string(data.velocity.size()) + ", radius " +
                            std::to_string(data.radius.size()) + ", temperature " +
                            std::to_string(data.temperature.size()) + ", body " +
                            std::to_string(data.body.size()) + ")");
  }
  const Status written = in_order(
      [&] { return file_.write(group + "/position", data.position); },
      [&] { return file_.write(group + "/velocity", data.velocity); },
      [&] { return file_.write(group + "/radius", data.radius); },
      [&] { return file_.write(group + "/temperature", data.temperature); },
      [&] { return file_.write(group + "/body", data.body); },
      [&] { return data.id.empty() ? Status{} : file_.write(group + "/id", data.id); },
      [&] { return file_.set_attribute(group, "time", time_s); }, [&] { return file_.flush(); });
  if (!written.ok()) return written;
  XdmfGasGrid gas;
  if (data.gas) {
    auto grid = write_gas_fields(group + "/gas", *data.gas);
    if (!grid.ok()) return grid.error();
    gas = *grid;
  }
  snapshots_[index] = XdmfSnapshot{index, time_s, n, gas};
  return write_xdmf();
}

Status ResultsWriter::write_elutriated(std::span<const particles::ElutriatedSphere> spheres) {
  if (Status s = check_open(); !s.ok()) return s;
  const auto [id, material, time, mass, temperature] = particles::elutriated_columns(spheres);
  return in_order([&] { return file_.write("/elutriation/id", std::span<const std::int32_t>(id)); },
                  [&] { return file_.write("/elutriation/time", std::span<const double>(time)); },
                  [&] { return file_.write("/elutriation/mass", std::span<const double>(mass)); },
                  [&] {
                    return file_.write("/elutriation/temperature",
                                       std::span<const double>(temperature));
                  });
}

Result<XdmfGasGrid> ResultsWriter::write_gas_fields(const std::string& group,
                                                    const gas::GasField& f) {
  const gas::GasGrid& g = f.grid;
  if (f.voidage.size() != g.cells() || f.pressure.size() != g.cells() ||
      f.temperature.size() != g.cells() || f.u.size() != g.x_faces() || f.v.size() != g.y_faces() ||
      f.w.size() != g.z_faces())
    return error(group, "gas fields do not match their grid of " + std::to_string(g.nx) + " × " +
                            std::to_string(g.ny) + " × " + std::to_string(g.nz) + " cells");
  // The staggered velocities averaged to the cell centres (v = 0 on a grid one cell thick).
  std::vector<Vec3> velocity(g.cells());
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        velocity[g.cell(i, j, k)] =
            Vec3(0.5 * (f.u[g.x_face(i, j, k)] + f.u[g.x_face(i + 1, j, k)]),
                 0.5 * (f.v[g.y_face(i, j, k)] + f.v[g.y_face(i, j + 1, k)]),
                 0.5 * (f.w[g.z_face(i, j, k)] + f.w[g.z_face(i, j, k + 1)]));
  const Status written = in_order(
      [&] { return file_.write(group + "/voidage", std::span<const double>(f.voidage)); },
      [&] { return file_.write(group + "/pressure", std::span<const double>(f.pressure)); },
      [&] {
        return file_.write(group + "/gas_temperature", std::span<const double>(f.temperature));
      },
      [&] { return file_.write(group + "/gas_velocity", std::span<const Vec3>(velocity)); },
      [&] { return file_.set_attribute(group, "nx", static_cast<std::int64_t>(g.nx)); },
      [&] { return file_.set_attribute(group, "ny", static_cast<std::int64_t>(g.ny)); },
      [&] { return file_.set_attribute(group, "nz", static_cast<std::int64_t>(g.nz)); },
      [&] { return file_.set_attribute(group, "width", g.width); },
      [&] { return file_.set_attribute(group, "thickness", g.thickness); },
      [&] { return file_.set_attribute(group, "height", g.height); },
      [&] { return file_.flush(); });
  if (!written.ok()) return written.error();
  return XdmfGasGrid{g.nx, g.nz, g.width, g.thickness, g.height, g.ny};
}

Status ResultsWriter::finish(const RunSummary& summary) {
  if (Status s = check_open(); !s.ok()) return s;
  for (const auto& [name, value] : summary.attributes)
    if (Status s = file_.set_attribute("/", name, value); !s.ok()) return s;
  return in_order(
      [&] { return file_.set_attribute("/", "wall_seconds", summary.wall_seconds); },
      [&] { return file_.set_attribute("/", "particle_steps", summary.particle_steps); },
      [&] { return file_.set_attribute("/", "status", summary.status); },
      [&] { return file_.close(); });
}

}  // namespace hotbed::io
