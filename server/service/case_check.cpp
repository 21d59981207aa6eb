#include "server/service/case_check.h"

#include <cmath>

#include "hotbed/case/to_params.h"
#include "hotbed/particles/particle_file.h"
#include "hotbed/sim/case_validation.h"

namespace hotbed::server {
namespace {

constexpr std::string_view kPrefix = "case_spec.";

std::vector<FieldError> prefixed(const std::vector<FieldError>& fields) {
  std::vector<FieldError> out;
  out.reserve(fields.size());
  for (const auto& f : fields) out.push_back({std::string(kPrefix) + f.field, f.message});
  return out;
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// A job carries its particle file: the server reads no path a client names.
std::optional<FieldError> check_file_carried(const v1::CaseSpec& spec) {
  if (!spec.particles().has_file() || !spec.particles().file().content().empty())
    return std::nullopt;
  return FieldError{"case_spec.particles.file.content",
                    "is empty: a job must carry its particle file (the server reads no client "
                    "path, got path \"" +
                        spec.particles().file().path() +
                        "\"); hotbed submit, validate and sweep and the Python client fill it in "
                        "from the path"};
}

// Counts and byte sizes of absurd cases (a step of 1e-300 s, 1e300 s of time) saturate here
// instead of overflowing; the limits then refuse them.
constexpr double kSaturated = 4.6e18;

std::int64_t saturated(double n) {
  return n < kSaturated ? static_cast<std::int64_t>(n) : static_cast<std::int64_t>(kSaturated);
}

std::int64_t steps(double time_s, double dt) {
  return time_s > 0.0 && dt > 0.0 ? saturated(std::round(time_s / dt)) : 0;
}

}  // namespace

std::optional<std::int64_t> count_particles(const params::CaseParams& p) {
  switch (p.insertion.kind) {
    case params::InsertionKind::kRandom: {
      std::int64_t n = 0;
      for (const auto& s : p.insertion.species) n += s.count;
      return n;
    }
    case params::InsertionKind::kExplicit:
      return static_cast<std::int64_t>(p.insertion.particles.size());
    case params::InsertionKind::kFile: {
      const auto file =
          p.insertion.file_content.empty()
              ? particles::read_particle_file(p.insertion.file)
              : particles::parse_particle_file(p.insertion.file_content, p.insertion.file);
      if (!file) return std::nullopt;
      return static_cast<std::int64_t>(file->particles.size());
    }
  }
  return std::nullopt;
}

std::vector<std::string> build_capabilities(bool tls, bool tokens) {
  std::vector<std::string> caps = {"dem", "gas"};
  if (tls) caps.emplace_back("tls");
  if (tokens) caps.emplace_back("tokens");
  return caps;
}

CaseCost estimate_cost(const params::CaseParams& p, std::int64_t particles,
                       double measured_throughput) {
  CaseCost c;
  const double dt = p.numerics.dem_time_step;
  const double settle = p.settling.enabled ? p.settling.duration : 0.0;
  c.particles = particles;
  c.cells =
      p.gas.enabled ? static_cast<std::int64_t>(p.gas.cells_x) * p.gas.cells_y * p.gas.cells_z : 0;
  c.dem_steps = saturated(static_cast<double>(steps(settle, dt)) +
                          static_cast<double>(steps(p.numerics.duration, dt)));
  c.particle_steps = saturated(static_cast<double>(c.particles) * static_cast<double>(c.dem_steps));
  c.simulated_time_s = settle + p.numerics.duration;
  c.memory_bytes = kBytesPerParticle * c.particles + 200 * c.cells + (16 << 20);
  // results.h5: a snapshot of 13 doubles per sphere every snapshot interval, a ~1 KiB
  // timeseries row per stats frame; checkpoint.h5: one state of ~30 doubles per sphere.
  const double total = c.simulated_time_s;
  const auto count = [&](double interval) {
    return interval > 0.0 ? std::floor(total / interval) + 1.0 : 1.0;
  };
  const auto n = static_cast<double>(c.particles);
  c.output_bytes = saturated(count(p.output.snapshot_interval) * n * 13 * 8 +
                             count(p.output.stats_interval) * 1024 + n * 30 * 8 + (64 << 10));
  c.throughput_measured = measured_throughput > 0.0;
  c.throughput_particle_steps_per_s =
      c.throughput_measured ? measured_throughput : kBuiltInParticleStepsPerS;
  c.wall_seconds_estimate =
      static_cast<double>(c.particle_steps) / c.throughput_particle_steps_per_s;
  return c;
}

CaseCheck check_case(const v1::CaseSpec& spec, const std::filesystem::path& base_dir,
                     const CaseLimits& limits, double measured_throughput) {
  CaseCheck out;
  if (const auto bad_path = check_file_carried(spec)) {
    out.violations.push_back(*bad_path);
    return out;
  }
  auto converted = casefile::to_params(spec, base_dir);
  if (!converted) {
    out.violations = prefixed(converted.error().fields);
    if (out.violations.empty()) {
      out.violations.push_back({"case_spec", converted.error().message});
    }
    return out;
  }
  out.params = std::move(*converted);
  params::ValidationReport report = sim::validate_rules(out.params);
  out.warnings = prefixed(report.warnings);
  if (!report.ok()) {
    out.violations = prefixed(report.errors);
    return out;
  }
  const auto particles = count_particles(out.params);
  if (!particles) {
    out.violations.push_back(
        {"case_spec.particles.file.path", "cannot be read: \"" + out.params.insertion.file + "\""});
    return out;
  }
  out.case_valid = true;
  out.cost = estimate_cost(out.params, *particles, measured_throughput);
  const CaseCost& c = *out.cost;

  if (limits.max_particles > 0 && c.particles > limits.max_particles) {
    out.violations.push_back({"case_spec.particles", std::to_string(c.particles) +
                                                         " particles over the server limit "
                                                         "of " +
                                                         std::to_string(limits.max_particles) +
                                                         " (max_particles)"});
  }
  if (limits.max_simulated_time_s > 0.0 && c.simulated_time_s > limits.max_simulated_time_s) {
    out.violations.push_back({"case_spec.numerics.duration_s",
                              number(c.simulated_time_s) +
                                  " s of simulated time (settling plus duration) over the "
                                  "server limit of " +
                                  number(limits.max_simulated_time_s) +
                                  " s (max_simulated_time_s)"});
  }
  if (limits.max_dem_steps > 0 && c.dem_steps > limits.max_dem_steps) {
    out.violations.push_back({"case_spec.numerics.dem_time_step_s",
                              std::to_string(c.dem_steps) +
                                  " DEM steps (settling plus duration over the step) over the "
                                  "server limit of " +
                                  std::to_string(limits.max_dem_steps) + " (max_dem_steps)"});
  }
  if (limits.max_cells > 0 && c.cells > limits.max_cells) {
    out.violations.push_back(
        {"case_spec.gas.cells_x", std::to_string(c.cells) + " gas cells over the server limit of " +
                                      std::to_string(limits.max_cells) + " (max_cells)"});
  }
  if (limits.max_output_bytes > 0 && c.output_bytes > limits.max_output_bytes) {
    out.violations.push_back(
        {"case_spec.output.snapshot_interval_s",
         std::to_string(c.output_bytes) + " bytes of estimated output over the server limit of " +
             std::to_string(limits.max_output_bytes) + " bytes (max_output_bytes)"});
  }
  // The spheres are built last, within the limits: what the run would refuse is refused here.
  if (!out.violations.empty()) return out;
  sim::check_initial_spheres(out.params, report);
  if (!report.ok()) {
    out.violations = prefixed(report.errors);
    out.case_valid = false;
    out.cost.reset();
  }
  return out;
}

}  // namespace hotbed::server
