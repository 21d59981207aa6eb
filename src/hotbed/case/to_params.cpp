#include "hotbed/case/to_params.h"

#include <set>
#include <string>
#include <system_error>

#include "hotbed/case/field_names.h"
#include "hotbed/case/utf8_fields.h"
#include "hotbed/core/job_id.h"
#include "hotbed/core/sha256.h"
#include "hotbed/params/field_checks.h"
#include "hotbed/params/validate.h"

namespace hotbed::casefile {
namespace {

namespace fs = std::filesystem;
using params::FieldChecks;

// Copies an optional scalar when the case sets it; the target keeps its default otherwise.
#define HOTBED_TAKE(target, message, field) \
  if ((message).has_##field()) (target) = (message).field()

Vec3 to_vec3(const v1::Vector3& v) { return Vec3(v.x(), v.y(), v.z()); }

void set_vector3(v1::Vector3* out, const Vec3& v) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

const char* source_name(params::InsertionKind kind) {
  switch (kind) {
    case params::InsertionKind::kRandom:
      return "PARTICLE_SOURCE_RANDOM";
    case params::InsertionKind::kExplicit:
      return "PARTICLE_SOURCE_EXPLICIT";
    case params::InsertionKind::kFile:
      return "PARTICLE_SOURCE_FILE";
  }
  return "";
}

class Converter {
 public:
  Converter(const fs::path& base_dir, std::vector<FieldError>& errors)
      : base_dir_(base_dir), check_(errors) {}

  params::CaseParams run(const v1::CaseSpec& s) {
    params::CaseParams p;
    if (!s.name().empty()) p.name = s.name();
    HOTBED_TAKE(p.seed, s, seed);
    materials(s, p);
    geometry(s.geometry(), p.geometry);
    particles(s.particles(), p);
    contact(s.contact(), p.contact);
    gravity(s.gravity(), p.gravity);
    gas(s.gas(), p.gas);
    energy(s.energy(), p.energy);
    bridges(s.bridges(), p.bridges);
    for (const v1::GlueGroup& g : s.agglomerates().glue_groups()) {
      p.agglomerates.glue_groups.emplace_back(g.particle_indices().begin(),
                                              g.particle_indices().end());
    }
    HOTBED_TAKE(p.agglomerates.frozen_rotation, s.agglomerates(), frozen_rotation);
    numerics(s.numerics(), p.numerics);
    settling(s.settling(), p.settling);
    output(s.output(), p.output);
    start_state(s, p);
    return p;
  }

 private:
  template <typename Enum>
  void unknown_enum(const std::string& field, Enum value,
                    const google::protobuf::EnumDescriptor* type) {
    check_.fail(field, "unknown value " + std::to_string(static_cast<int>(value)) +
                           "; expected one of " + enum_value_names(*type));
  }

  params::SideWallCondition wall_condition(const std::string& field, v1::SideWallCondition c) {
    switch (c) {
      case v1::SIDE_WALL_CONDITION_UNSPECIFIED:
      case v1::SIDE_WALL_CONDITION_NO_SLIP:
        return params::SideWallCondition::kNoSlip;
      case v1::SIDE_WALL_CONDITION_FREE_SLIP:
        return params::SideWallCondition::kFreeSlip;
      default:
        unknown_enum(field, c, v1::SideWallCondition_descriptor());
        return params::SideWallCondition::kNoSlip;
    }
  }

  Vec3 vector(const v1::Vector3& v, const std::string& field) {
    const Vec3 out = to_vec3(v);
    check_.finite(field + ".x", out.x());
    check_.finite(field + ".y", out.y());
    check_.finite(field + ".z", out.z());
    return out;
  }

  void materials(const v1::CaseSpec& s, params::CaseParams& p) {
    if (s.materials().empty()) return;  // the default polyethylene
    p.materials.clear();
    for (int i = 0; i < s.materials_size(); ++i) {
      const v1::Material& m = s.materials(i);
      const std::string f = index_path("materials", i) + ".";
      params::MaterialParams out;
      if (!m.name().empty()) out.name = m.name();
      HOTBED_TAKE(out.density, m, density_kg_per_m3);
      HOTBED_TAKE(out.heat_capacity, m, heat_capacity_j_per_kg_k);
      HOTBED_TAKE(out.tensile_strength, m, tensile_strength_pa);
      HOTBED_TAKE(out.surface_tension, m, surface_tension_n_per_m);
      HOTBED_TAKE(out.softening_temperature, m, softening_temperature_k);
      HOTBED_TAKE(out.viscosity_prefactor, m, viscosity_prefactor_pa_s);
      HOTBED_TAKE(out.activation_energy, m, activation_energy_j_per_mol);
      HOTBED_TAKE(out.youngs_modulus, m, youngs_modulus_pa);
      HOTBED_TAKE(out.poisson_ratio, m, poisson_ratio);
      check_.positive(f + "youngs_modulus_pa", out.youngs_modulus);
      check_.in_interval(f + "poisson_ratio", out.poisson_ratio, -1.0, 0.5, true, true);
      check_.positive(f + "density_kg_per_m3", out.density);
      check_.positive(f + "heat_capacity_j_per_kg_k", out.heat_capacity);
      check_.non_negative(f + "tensile_strength_pa", out.tensile_strength);
      check_.non_negative(f + "surface_tension_n_per_m", out.surface_tension);
      check_.positive(f + "softening_temperature_k", out.softening_temperature);
      check_.positive(f + "viscosity_prefactor_pa_s", out.viscosity_prefactor);
      check_.non_negative(f + "activation_energy_j_per_mol", out.activation_energy);
      p.materials.push_back(std::move(out));
    }
  }

  void geometry(const v1::Geometry& g, params::GeometryParams& out) {
    HOTBED_TAKE(out.width, g, width_m);
    HOTBED_TAKE(out.thickness, g, thickness_m);
    HOTBED_TAKE(out.height, g, height_m);
    // Up to kMaxBedSize: beyond that the case is a typo, and its cells and steps overflow.
    for (const auto& [field, value] : {std::pair{"geometry.width_m", out.width},
                                       std::pair{"geometry.thickness_m", out.thickness},
                                       std::pair{"geometry.height_m", out.height}})
      check_.in_interval(field, value, 0.0, params::kMaxBedSize, true, false);
    const v1::Walls& w = g.walls();
    HOTBED_TAKE(out.walls.x_low, w, x_low);
    HOTBED_TAKE(out.walls.x_high, w, x_high);
    HOTBED_TAKE(out.walls.y_low, w, y_low);
    HOTBED_TAKE(out.walls.y_high, w, y_high);
    HOTBED_TAKE(out.walls.bottom, w, bottom);
  }

  // Which of species, explicit_particles and file the case uses (PARTICLE_SOURCE_UNSPECIFIED
  // infers it), and a complaint about each part given but not used.
  params::InsertionKind source(const v1::Particles& s) {
    const bool has_random =
        s.species_size() > 0 || s.has_region() || s.has_max_attempts_per_particle();
    const bool has_explicit = s.explicit_particles_size() > 0;
    const bool has_file = s.has_file();
    params::InsertionKind kind = params::InsertionKind::kRandom;
    switch (s.source()) {
      case v1::PARTICLE_SOURCE_UNSPECIFIED:
        if (int(has_random) + int(has_explicit) + int(has_file) > 1) {
          check_.fail("particles.source",
                      "must be set when more than one of species, explicit_particles and file "
                      "is given");
          return has_explicit ? params::InsertionKind::kExplicit
                 : has_file   ? params::InsertionKind::kFile
                              : params::InsertionKind::kRandom;
        }
        if (has_explicit) return params::InsertionKind::kExplicit;
        if (has_file) return params::InsertionKind::kFile;
        return params::InsertionKind::kRandom;
      case v1::PARTICLE_SOURCE_RANDOM:
        kind = params::InsertionKind::kRandom;
        break;
      case v1::PARTICLE_SOURCE_EXPLICIT:
        kind = params::InsertionKind::kExplicit;
        break;
      case v1::PARTICLE_SOURCE_FILE:
        kind = params::InsertionKind::kFile;
        break;
      default:
        unknown_enum("particles.source", s.source(), v1::ParticleSource_descriptor());
        return kind;
    }
    const std::string unused = std::string("is not used with ") + source_name(kind);
    if (kind != params::InsertionKind::kRandom) {
      if (s.species_size() > 0) check_.fail("particles.species", unused);
      if (s.has_region()) check_.fail("particles.region", unused);
      if (s.has_max_attempts_per_particle()) {
        check_.fail("particles.max_attempts_per_particle", unused);
      }
    }
    if (kind != params::InsertionKind::kExplicit && has_explicit) {
      check_.fail("particles.explicit_particles", unused);
    }
    if (kind != params::InsertionKind::kFile && has_file) check_.fail("particles.file", unused);
    return kind;
  }

  void particles(const v1::Particles& s, params::CaseParams& p) {
    params::InsertionParams& out = p.insertion;
    out.kind = source(s);
    for (int i = 0; i < s.species_size(); ++i) {
      const v1::Species& sp = s.species(i);
      const std::string f = index_path("particles.species", i) + ".";
      params::SpeciesParams o;
      HOTBED_TAKE(o.count, sp, count);
      HOTBED_TAKE(o.diameter, sp, diameter_m);
      HOTBED_TAKE(o.material, sp, material);
      HOTBED_TAKE(o.temperature, sp, temperature_k);
      check_.at_least(f + "count", o.count, 0);
      check_.positive(f + "diameter_m", o.diameter);
      check_.positive(f + "temperature_k", o.temperature);
      out.species.push_back(o);
    }
    const Vec3 bed(p.geometry.width, p.geometry.thickness, p.geometry.height);
    out.region_min = s.region().has_min_m() ? vector(s.region().min_m(), "particles.region.min_m")
                                            : Vec3::Zero();
    out.region_max =
        s.region().has_max_m() ? vector(s.region().max_m(), "particles.region.max_m") : bed;
    HOTBED_TAKE(out.max_attempts_per_particle, s, max_attempts_per_particle);
    check_.at_least("particles.max_attempts_per_particle", out.max_attempts_per_particle, 1);

    for (int i = 0; i < s.explicit_particles_size(); ++i) {
      const v1::ExplicitParticle& q = s.explicit_particles(i);
      const std::string f = index_path("particles.explicit_particles", i) + ".";
      params::ExplicitParticle o;
      o.position = vector(q.position_m(), f + "position_m");
      o.velocity = vector(q.velocity_m_per_s(), f + "velocity_m_per_s");
      o.angular_velocity = vector(q.angular_velocity_rad_per_s(), f + "angular_velocity_rad_per_s");
      HOTBED_TAKE(o.diameter, q, diameter_m);
      HOTBED_TAKE(o.temperature, q, temperature_k);
      HOTBED_TAKE(o.material, q, material);
      check_.positive(f + "diameter_m", o.diameter);
      check_.positive(f + "temperature_k", o.temperature);
      out.particles.push_back(o);
    }

    const v1::ParticleFile& file = s.file();
    HOTBED_TAKE(out.file_temperature, file, temperature_k);
    check_.positive("particles.file.temperature_k", out.file_temperature);
    out.file_type_material.assign(file.type_material().begin(), file.type_material().end());
    if (!file.content().empty()) {
      // The case carries the file: nothing to find on disk, the path only names it.
      out.file = file.path();
      out.file_content = file.content();
      if (!file.sha256().empty() && file.sha256() != sha256_hex(file.content()))
        check_.fail("particles.file.sha256",
                    "is " + file.sha256() + ", but the content's is " + sha256_hex(file.content()));
      if (file.path().empty()) check_.fail("particles.file.path", "must name the particle file");
    } else if (!file.path().empty()) {
      fs::path path(file.path());
      if (path.is_relative() && !base_dir_.empty()) path = base_dir_ / path;
      // Absolute, so that a later resolution against any folder leaves it as it is.
      std::error_code ec;
      const fs::path absolute = fs::absolute(path, ec);
      path = (ec ? path : absolute).lexically_normal();
      out.file = path.string();
      if (out.kind == params::InsertionKind::kFile && !fs::is_regular_file(path, ec)) {
        check_.fail("particles.file.path", "no such file: " + out.file);
      }
    } else if (out.kind == params::InsertionKind::kFile) {
      check_.fail("particles.file.path", "must name the particle file");
    }
  }

  void contact(const v1::Contact& c, params::ContactParams& out) {
    HOTBED_TAKE(out.normal_stiffness, c, normal_stiffness_n_per_m);
    HOTBED_TAKE(out.restitution, c, restitution);
    HOTBED_TAKE(out.friction, c, friction);
    HOTBED_TAKE(out.tangential_stiffness_ratio, c, tangential_stiffness_ratio);
    HOTBED_TAKE(out.tangential_damping_ratio, c, tangential_damping_ratio);
    out.wall_friction = c.has_wall_friction() ? c.wall_friction() : out.friction;
    check_.positive("contact.normal_stiffness_n_per_m", out.normal_stiffness);
    check_.in_interval("contact.restitution", out.restitution, 0.0, 1.0, true, false);
    check_.non_negative("contact.friction", out.friction);
    check_.positive("contact.tangential_stiffness_ratio", out.tangential_stiffness_ratio);
    // η_t/η_n above 1 damps the tangential spring past critical, which the explicit step
    // cannot follow.
    check_.in_interval("contact.tangential_damping_ratio", out.tangential_damping_ratio, 0.0, 1.0,
                       false, false);
    if (c.has_wall_friction()) check_.non_negative("contact.wall_friction", out.wall_friction);
    HOTBED_TAKE(out.normal_model, c, normal_model);
    HOTBED_TAKE(out.damping_model, c, damping_model);
    HOTBED_TAKE(out.tangential_model, c, tangential_model);
    HOTBED_TAKE(out.expected_impact_speed, c, expected_impact_speed_m_per_s);
    check_.positive("contact.expected_impact_speed_m_per_s", out.expected_impact_speed);
    if (c.has_wall_youngs_modulus_pa()) {
      out.wall_youngs_modulus = c.wall_youngs_modulus_pa();
      check_.positive("contact.wall_youngs_modulus_pa", *out.wall_youngs_modulus);
    }
    if (c.has_wall_poisson_ratio()) {
      out.wall_poisson_ratio = c.wall_poisson_ratio();
      check_.in_interval("contact.wall_poisson_ratio", *out.wall_poisson_ratio, -1.0, 0.5, true,
                         true);
    }
  }

  void gravity(const v1::Gravity& g, params::GravityParams& out) {
    HOTBED_TAKE(out.enabled, g, enabled);
    if (g.has_acceleration_m_per_s2()) {
      out.acceleration = vector(g.acceleration_m_per_s2(), "gravity.acceleration_m_per_s2");
      for (int a = 0; a < 3; ++a)
        check_.in_interval(std::string("gravity.acceleration_m_per_s2.") + "xyz"[a],
                           out.acceleration[a], -params::kMaxAcceleration, params::kMaxAcceleration,
                           false, false);
    }
  }

  void gas(const v1::Gas& g, params::GasParams& out) {
    HOTBED_TAKE(out.enabled, g, enabled);
    switch (g.properties()) {
      case v1::GAS_PROPERTIES_UNSPECIFIED:
      case v1::GAS_PROPERTIES_TABLE:
        out.properties = params::GasProperties::kTable;
        break;
      case v1::GAS_PROPERTIES_PHYSICAL_AIR:
        out.properties = params::GasProperties::kPhysicalAir;
        break;
      default:
        unknown_enum("gas.properties", g.properties(), v1::GasProperties_descriptor());
    }
    HOTBED_TAKE(out.viscosity, g, viscosity_pa_s);
    HOTBED_TAKE(out.conductivity, g, conductivity_w_per_m_k);
    HOTBED_TAKE(out.heat_capacity, g, heat_capacity_j_per_kg_k);
    HOTBED_TAKE(out.density, g, density_kg_per_m3);
    HOTBED_TAKE(out.molar_mass, g, molar_mass_kg_per_mol);
    HOTBED_TAKE(out.outlet_pressure, g, outlet_pressure_pa);
    HOTBED_TAKE(out.inlet_superficial_velocity, g, inlet_superficial_velocity_m_per_s);
    HOTBED_TAKE(out.inlet_temperature, g, inlet_temperature_k);
    HOTBED_TAKE(out.inlet_velocity_ramp, g, inlet_velocity_ramp_s);
    HOTBED_TAKE(out.cells_x, g, cells_x);
    HOTBED_TAKE(out.cells_y, g, cells_y);
    HOTBED_TAKE(out.cells_z, g, cells_z);
    switch (g.drag()) {
      case v1::DRAG_MODEL_UNSPECIFIED:
      case v1::DRAG_MODEL_GIDASPOW:
        out.drag = params::DragModel::kGidaspow;
        break;
      case v1::DRAG_MODEL_HUILIN_GIDASPOW:
        out.drag = params::DragModel::kHuilinGidaspow;
        break;
      default:
        unknown_enum("gas.drag", g.drag(), v1::DragModel_descriptor());
    }
    out.side_walls = wall_condition("gas.side_walls", g.side_walls());
    out.front_back_walls = wall_condition("gas.front_back_walls", g.front_back_walls());
    switch (g.voidage_model()) {
      case v1::VOIDAGE_MODEL_UNSPECIFIED:
      case v1::VOIDAGE_MODEL_SLAB:
        out.voidage_model = params::VoidageModel::kSlab;
        break;
      case v1::VOIDAGE_MODEL_MONOLAYER_3D:
        out.voidage_model = params::VoidageModel::kMonolayer3D;
        break;
      default:
        unknown_enum("gas.voidage_model", g.voidage_model(), v1::VoidageModel_descriptor());
    }
    HOTBED_TAKE(out.voidage_floor, g, voidage_floor);
    HOTBED_TAKE(out.initial_temperature, g, initial_temperature_k);
    if (g.has_jet()) jet(g.jet(), out.jet);
    check_.positive("gas.viscosity_pa_s", out.viscosity);
    check_.positive("gas.conductivity_w_per_m_k", out.conductivity);
    check_.positive("gas.heat_capacity_j_per_kg_k", out.heat_capacity);
    // A gas is lighter than 100 kg/m³ (air at 100 bar) and its molecules than 1 kg/mol.
    check_.in_interval("gas.density_kg_per_m3", out.density, 0.0, 100.0, false, false);
    check_.in_interval("gas.molar_mass_kg_per_mol", out.molar_mass, 0.0, 1.0, true, false);
    check_.positive("gas.outlet_pressure_pa", out.outlet_pressure);
    check_.non_negative("gas.inlet_superficial_velocity_m_per_s", out.inlet_superficial_velocity);
    check_.positive("gas.inlet_temperature_k", out.inlet_temperature);
    check_.non_negative("gas.inlet_velocity_ramp_s", out.inlet_velocity_ramp);
    check_.at_least("gas.cells_x", out.cells_x, 1);
    check_.at_least("gas.cells_y", out.cells_y, 1);
    check_.at_least("gas.cells_z", out.cells_z, 1);
    check_.in_interval("gas.voidage_floor", out.voidage_floor, 0.0, 1.0, true, true);
    check_.positive("gas.initial_temperature_k", out.initial_temperature);
  }

  void jet(const v1::InletJet& j, params::InletJetParams& out) {
    out.enabled = true;
    HOTBED_TAKE(out.x, j, x_m);
    HOTBED_TAKE(out.y, j, y_m);
    HOTBED_TAKE(out.width, j, width_m);
    HOTBED_TAKE(out.velocity, j, superficial_velocity_m_per_s);
    HOTBED_TAKE(out.start, j, start_s);
    HOTBED_TAKE(out.duration, j, duration_s);
    check_.positive("gas.jet.width_m", out.width);
    check_.non_negative("gas.jet.superficial_velocity_m_per_s", out.velocity);
    check_.non_negative("gas.jet.start_s", out.start);
    check_.positive("gas.jet.duration_s", out.duration);
  }

  void energy(const v1::Energy& e, params::EnergyParams& out) {
    HOTBED_TAKE(out.enabled, e, enabled);
    switch (e.nusselt()) {
      case v1::NUSSELT_MODEL_UNSPECIFIED:
      case v1::NUSSELT_MODEL_RANZ_MARSHALL:
        out.nusselt = params::NusseltModel::kRanzMarshall;
        break;
      case v1::NUSSELT_MODEL_GUNN:
        out.nusselt = params::NusseltModel::kGunn;
        break;
      default:
        unknown_enum("energy.nusselt", e.nusselt(), v1::NusseltModel_descriptor());
    }
    HOTBED_TAKE(out.contact_conduction, e, contact_conduction);
  }

  void bridges(const v1::Bridges& b, params::BridgeParams& out) {
    HOTBED_TAKE(out.enabled, b, enabled);
    switch (b.radius()) {
      case v1::BRIDGE_RADIUS_UNSPECIFIED:
      case v1::BRIDGE_RADIUS_REDUCED:
        out.radius = params::BridgeRadius::kReduced;
        break;
      case v1::BRIDGE_RADIUS_PARTICLE:
        out.radius = params::BridgeRadius::kParticle;
        break;
      default:
        unknown_enum("bridges.radius", b.radius(), v1::BridgeRadius_descriptor());
    }
    switch (b.judgement()) {
      case v1::BRIDGE_JUDGEMENT_UNSPECIFIED:
      case v1::BRIDGE_JUDGEMENT_AT_SEPARATION:
        out.judgement = params::BridgeJudgement::kAtSeparation;
        break;
      case v1::BRIDGE_JUDGEMENT_CONTINUOUS:
        out.judgement = params::BridgeJudgement::kContinuous;
        break;
      default:
        unknown_enum("bridges.judgement", b.judgement(), v1::BridgeJudgement_descriptor());
    }
    HOTBED_TAKE(out.neck_cap, b, neck_cap);
    check_.in_interval("bridges.neck_cap", out.neck_cap, 0.0, 1.0, true, false);
    HOTBED_TAKE(out.start_delay, b, start_delay_s);
    check_.non_negative("bridges.start_delay_s", out.start_delay);
  }

  void numerics(const v1::Numerics& n, params::NumericsParams& out) {
    HOTBED_TAKE(out.dem_time_step, n, dem_time_step_s);
    HOTBED_TAKE(out.cfd_time_step, n, cfd_time_step_s);
    HOTBED_TAKE(out.duration, n, duration_s);
    HOTBED_TAKE(out.neighbor_skin, n, neighbor_skin_m);
    check_.positive("numerics.dem_time_step_s", out.dem_time_step);
    check_.positive("numerics.cfd_time_step_s", out.cfd_time_step);
    check_.non_negative("numerics.duration_s", out.duration);
    check_.non_negative("numerics.neighbor_skin_m", out.neighbor_skin);
  }

  void start_state(const v1::CaseSpec& s, params::CaseParams& p) {
    if (!s.has_start_state()) return;
    const v1::StartState& in = s.start_state();
    params::StartStateParams& out = p.start_state;
    HOTBED_TAKE(out.gas, in, gas);
    out.job_id = in.job_id();
    if (!in.checkpoint_path().empty()) {
      const fs::path path(in.checkpoint_path());
      out.checkpoint_path = (path.is_absolute() ? path : base_dir_ / path).lexically_normal();
    }
    if (!out.checkpoint_path.empty() && !out.job_id.empty())
      check_.fail("start_state", "set checkpoint_path or job_id, not both (got \"" +
                                     in.checkpoint_path() + "\" and \"" + out.job_id + "\")");
    if (!out.job_id.empty() && !is_job_id(out.job_id))
      check_.fail("start_state.job_id",
                  "must be \"j-\" and 16 lower-case hex digits, got \"" + out.job_id + "\"");
    if (in.has_gas() && !out.enabled())
      check_.fail("start_state.gas", "needs start_state.checkpoint_path or start_state.job_id");
  }

  void settling(const v1::Settling& s, params::SettlingParams& out) {
    HOTBED_TAKE(out.enabled, s, enabled);
    HOTBED_TAKE(out.duration, s, duration_s);
    check_.non_negative("settling.duration_s", out.duration);
  }

  void output(const v1::Output& o, params::OutputParams& out) {
    HOTBED_TAKE(out.stats_interval, o, stats_interval_s);
    HOTBED_TAKE(out.snapshot_interval, o, snapshot_interval_s);
    HOTBED_TAKE(out.checkpoint_interval, o, checkpoint_interval_s);
    HOTBED_TAKE(out.agglomerate_size_bins, o, agglomerate_size_bins);
    HOTBED_TAKE(out.log_bins, o, log_bins);
    HOTBED_TAKE(out.pressure_sample_interval, o, pressure_sample_interval_s);
    check_.positive("output.stats_interval_s", out.stats_interval);
    check_.non_negative("output.snapshot_interval_s", out.snapshot_interval);
    check_.non_negative("output.checkpoint_interval_s", out.checkpoint_interval);
    check_.at_least("output.agglomerate_size_bins", out.agglomerate_size_bins, 2);
    check_.at_least("output.log_bins", out.log_bins, 1);
    check_.non_negative("output.pressure_sample_interval_s", out.pressure_sample_interval);
  }

  const fs::path& base_dir_;
  FieldChecks check_;
};

#undef HOTBED_TAKE

}  // namespace

params::CaseParams convert_case(const v1::CaseSpec& spec, const fs::path& base_dir,
                                std::vector<FieldError>& errors) {
  return Converter(base_dir, errors).run(spec);
}

Result<params::CaseParams> to_params(const v1::CaseSpec& spec, const fs::path& base_dir) {
  try {
    std::vector<FieldError> errors = utf8_field_errors(spec);
    params::CaseParams p = convert_case(spec, base_dir, errors);
    // A field already at fault keeps its first complaint; the validator repeats some rules.
    std::set<std::string> named;
    for (const FieldError& e : errors) named.insert(e.field);
    for (FieldError& e : params::validate(p).errors) {
      if (named.insert(e.field).second) errors.push_back(std::move(e));
    }
    if (errors.empty()) return p;
    const std::size_t n = errors.size();
    return Error{"invalid case: " + std::to_string(n) + (n == 1 ? " problem" : " problems"),
                 std::move(errors)};
  } catch (const std::exception& e) {
    return Error{std::string("invalid case: ") + e.what()};
  }
}

v1::CaseSpec to_spec(const params::CaseParams& p) {
  v1::CaseSpec s;
  s.set_name(p.name);
  s.set_seed(p.seed);
  for (const params::MaterialParams& m : p.materials) {
    v1::Material* o = s.add_materials();
    o->set_name(m.name);
    o->set_density_kg_per_m3(m.density);
    o->set_heat_capacity_j_per_kg_k(m.heat_capacity);
    o->set_tensile_strength_pa(m.tensile_strength);
    o->set_surface_tension_n_per_m(m.surface_tension);
    o->set_softening_temperature_k(m.softening_temperature);
    o->set_viscosity_prefactor_pa_s(m.viscosity_prefactor);
    o->set_activation_energy_j_per_mol(m.activation_energy);
    o->set_youngs_modulus_pa(m.youngs_modulus);
    o->set_poisson_ratio(m.poisson_ratio);
  }

  const params::InsertionParams& in = p.insertion;
  v1::Particles* particles = s.mutable_particles();
  const Vec3 bed(p.geometry.width, p.geometry.thickness, p.geometry.height);
  switch (in.kind) {
    case params::InsertionKind::kRandom: {
      particles->set_source(v1::PARTICLE_SOURCE_RANDOM);
      for (const params::SpeciesParams& sp : in.species) {
        v1::Species* o = particles->add_species();
        o->set_count(sp.count);
        o->set_diameter_m(sp.diameter);
        o->set_material(sp.material);
        o->set_temperature_k(sp.temperature);
      }
      const bool whole_bed = in.region_min.isZero(0.0) && in.region_max.isZero(0.0);
      set_vector3(particles->mutable_region()->mutable_min_m(), in.region_min);
      set_vector3(particles->mutable_region()->mutable_max_m(), whole_bed ? bed : in.region_max);
      particles->set_max_attempts_per_particle(in.max_attempts_per_particle);
      break;
    }
    case params::InsertionKind::kExplicit:
      particles->set_source(v1::PARTICLE_SOURCE_EXPLICIT);
      for (const params::ExplicitParticle& q : in.particles) {
        v1::ExplicitParticle* o = particles->add_explicit_particles();
        set_vector3(o->mutable_position_m(), q.position);
        set_vector3(o->mutable_velocity_m_per_s(), q.velocity);
        set_vector3(o->mutable_angular_velocity_rad_per_s(), q.angular_velocity);
        o->set_diameter_m(q.diameter);
        o->set_temperature_k(q.temperature);
        o->set_material(q.material);
      }
      break;
    case params::InsertionKind::kFile: {
      particles->set_source(v1::PARTICLE_SOURCE_FILE);
      v1::ParticleFile* f = particles->mutable_file();
      f->set_path(in.file);
      if (!in.file_content.empty()) {
        f->set_content(in.file_content);
        f->set_sha256(sha256_hex(in.file_content));
      }
      f->set_temperature_k(in.file_temperature);
      for (const int m : in.file_type_material) f->add_type_material(m);
      break;
    }
  }

  v1::Geometry* g = s.mutable_geometry();
  g->set_width_m(p.geometry.width);
  g->set_thickness_m(p.geometry.thickness);
  g->set_height_m(p.geometry.height);
  v1::Walls* w = g->mutable_walls();
  w->set_x_low(p.geometry.walls.x_low);
  w->set_x_high(p.geometry.walls.x_high);
  w->set_y_low(p.geometry.walls.y_low);
  w->set_y_high(p.geometry.walls.y_high);
  w->set_bottom(p.geometry.walls.bottom);

  v1::Contact* c = s.mutable_contact();
  c->set_normal_stiffness_n_per_m(p.contact.normal_stiffness);
  c->set_restitution(p.contact.restitution);
  c->set_friction(p.contact.friction);
  c->set_tangential_stiffness_ratio(p.contact.tangential_stiffness_ratio);
  c->set_tangential_damping_ratio(p.contact.tangential_damping_ratio);
  c->set_wall_friction(p.contact.wall_friction);
  c->set_normal_model(p.contact.normal_model);
  c->set_damping_model(p.contact.damping_model);
  c->set_tangential_model(p.contact.tangential_model);
  c->set_expected_impact_speed_m_per_s(p.contact.expected_impact_speed);
  if (p.contact.wall_youngs_modulus) c->set_wall_youngs_modulus_pa(*p.contact.wall_youngs_modulus);
  if (p.contact.wall_poisson_ratio) c->set_wall_poisson_ratio(*p.contact.wall_poisson_ratio);

  s.mutable_gravity()->set_enabled(p.gravity.enabled);
  set_vector3(s.mutable_gravity()->mutable_acceleration_m_per_s2(), p.gravity.acceleration);

  v1::Gas* gas = s.mutable_gas();
  gas->set_enabled(p.gas.enabled);
  gas->set_properties(p.gas.properties == params::GasProperties::kPhysicalAir
                          ? v1::GAS_PROPERTIES_PHYSICAL_AIR
                          : v1::GAS_PROPERTIES_TABLE);
  gas->set_viscosity_pa_s(p.gas.viscosity);
  gas->set_conductivity_w_per_m_k(p.gas.conductivity);
  gas->set_heat_capacity_j_per_kg_k(p.gas.heat_capacity);
  gas->set_density_kg_per_m3(p.gas.density);
  gas->set_molar_mass_kg_per_mol(p.gas.molar_mass);
  gas->set_outlet_pressure_pa(p.gas.outlet_pressure);
  gas->set_inlet_superficial_velocity_m_per_s(p.gas.inlet_superficial_velocity);
  gas->set_inlet_temperature_k(p.gas.inlet_temperature);
  gas->set_cells_x(p.gas.cells_x);
  gas->set_cells_z(p.gas.cells_z);
  // Only for a 3-D grid: a case one cell thick reads back as it was written, its hash unchanged.
  if (p.gas.cells_y != 1) {
    gas->set_cells_y(p.gas.cells_y);
    gas->set_front_back_walls(p.gas.front_back_walls == params::SideWallCondition::kFreeSlip
                                  ? v1::SIDE_WALL_CONDITION_FREE_SLIP
                                  : v1::SIDE_WALL_CONDITION_NO_SLIP);
  }
  gas->set_drag(p.gas.drag == params::DragModel::kHuilinGidaspow ? v1::DRAG_MODEL_HUILIN_GIDASPOW
                                                                 : v1::DRAG_MODEL_GIDASPOW);
  gas->set_side_walls(p.gas.side_walls == params::SideWallCondition::kFreeSlip
                          ? v1::SIDE_WALL_CONDITION_FREE_SLIP
                          : v1::SIDE_WALL_CONDITION_NO_SLIP);
  gas->set_voidage_floor(p.gas.voidage_floor);
  gas->set_initial_temperature_k(p.gas.initial_temperature);
  // Only when on: a case without a ramp reads back as it was written, its hash unchanged.
  if (p.gas.inlet_velocity_ramp > 0.0) gas->set_inlet_velocity_ramp_s(p.gas.inlet_velocity_ramp);
  if (p.gas.voidage_model == params::VoidageModel::kMonolayer3D)
    gas->set_voidage_model(v1::VOIDAGE_MODEL_MONOLAYER_3D);
  if (p.gas.jet.enabled) {
    v1::InletJet* jet = gas->mutable_jet();
    jet->set_x_m(p.gas.jet.x);
    jet->set_y_m(p.gas.jet.y);
    jet->set_width_m(p.gas.jet.width);
    jet->set_superficial_velocity_m_per_s(p.gas.jet.velocity);
    jet->set_start_s(p.gas.jet.start);
    jet->set_duration_s(p.gas.jet.duration);
  }

  v1::Energy* e = s.mutable_energy();
  e->set_enabled(p.energy.enabled);
  e->set_nusselt(p.energy.nusselt == params::NusseltModel::kGunn ? v1::NUSSELT_MODEL_GUNN
                                                                 : v1::NUSSELT_MODEL_RANZ_MARSHALL);
  e->set_contact_conduction(p.energy.contact_conduction);

  v1::Bridges* b = s.mutable_bridges();
  b->set_enabled(p.bridges.enabled);
  b->set_radius(p.bridges.radius == params::BridgeRadius::kParticle ? v1::BRIDGE_RADIUS_PARTICLE
                                                                    : v1::BRIDGE_RADIUS_REDUCED);
  b->set_judgement(p.bridges.judgement == params::BridgeJudgement::kContinuous
                       ? v1::BRIDGE_JUDGEMENT_CONTINUOUS
                       : v1::BRIDGE_JUDGEMENT_AT_SEPARATION);
  b->set_neck_cap(p.bridges.neck_cap);
  b->set_start_delay_s(p.bridges.start_delay);

  v1::Agglomerates* a = s.mutable_agglomerates();
  for (const auto& group : p.agglomerates.glue_groups) {
    v1::GlueGroup* o = a->add_glue_groups();
    for (const int index : group) o->add_particle_indices(index);
  }
  a->set_frozen_rotation(p.agglomerates.frozen_rotation);

  v1::Numerics* n = s.mutable_numerics();
  n->set_dem_time_step_s(p.numerics.dem_time_step);
  n->set_cfd_time_step_s(p.numerics.cfd_time_step);
  n->set_duration_s(p.numerics.duration);
  n->set_neighbor_skin_m(p.numerics.neighbor_skin);

  s.mutable_settling()->set_enabled(p.settling.enabled);
  s.mutable_settling()->set_duration_s(p.settling.duration);

  v1::Output* o = s.mutable_output();
  o->set_stats_interval_s(p.output.stats_interval);
  o->set_snapshot_interval_s(p.output.snapshot_interval);
  o->set_checkpoint_interval_s(p.output.checkpoint_interval);
  o->set_agglomerate_size_bins(p.output.agglomerate_size_bins);
  o->set_log_bins(p.output.log_bins);
  o->set_pressure_sample_interval_s(p.output.pressure_sample_interval);

  if (p.start_state.enabled()) {
    v1::StartState* st = s.mutable_start_state();
    st->set_checkpoint_path(p.start_state.checkpoint_path);
    st->set_job_id(p.start_state.job_id);
    st->set_gas(p.start_state.gas);
  }
  return s;
}

}  // namespace hotbed::casefile
