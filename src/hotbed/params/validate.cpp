#include "hotbed/params/validate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unordered_map>
#include <utility>

#include "hotbed/contact/contact_law_builder.h"
#include "hotbed/contact/law_registry.h"
#include "hotbed/core/constants.h"
#include "hotbed/params/field_checks.h"

namespace hotbed::params {
namespace {

// Fewer DEM steps per collision than this resolve the contact force poorly (PHYSICS.md §2).
constexpr double kMinStepsPerCollision = 20.0;
// Random sequential placement jams near this solid fraction in a bed about one sphere thick.
constexpr double kInsertionFractionWarning = 0.3;
// The densest packing of equal spheres, π / (3 √2): no insertion can exceed it.
constexpr double kDensestPacking = 0.74048;
// CFD cells narrower than this many of the largest diameters give a noisy voidage.
constexpr double kMinCellDiameters = 2.0;
// On a grid more than one cell thick, cells under this many diameters are refused: one sphere
// would fill (π/6)/1.5³ = 15.5 % of a cell, and the CIC kernel (one cell wide) no longer
// averages over several spheres (coupling/voidage_deposition.h).
constexpr double kMinCellDiameters3D = 1.5;
// Relative slack for comparisons of lengths that may be equal up to rounding.
constexpr double kLengthSlack = 1e-12;

// The most DEM steps of one phase: far below 2⁶³, far above anything that finishes.
constexpr double kMaxDemSteps = 1e15;

constexpr std::array<const char*, 3> kAxis = {"x", "y", "z"};

// Spheres of one size and material, with the field that sets their diameter.
struct SphereGroup {
  double diameter = 0.0;
  int material = 0;
  long long count = 0;
  std::string field;
  double mass = 0.0;
};

std::string index_field(const std::string& base, std::size_t i) {
  return base + "[" + std::to_string(i) + "]";
}

std::string millimetres(double diameter) { return format_approx(diameter * 1e3) + " mm"; }

class Validator {
 public:
  explicit Validator(const CaseParams& p) : p_(p), check_(report_.errors) {}

  ValidationReport run() {
    check_intervals();
    collect_spheres();
    check_materials();
    check_fit();
    check_region();
    check_explicit_positions();
    check_time_step();
    check_cfd_step();
    check_glue_groups();
    check_couplings();
    return std::move(report_);
  }

 private:
  void warn(const std::string& field, std::string message) {
    report_.warnings.push_back(FieldError{field, std::move(message)});
  }

  bool material_exists(int m) const {
    return m >= 0 && static_cast<std::size_t>(m) < p_.materials.size();
  }

  Vec3 bed() const { return Vec3(p_.geometry.width, p_.geometry.thickness, p_.geometry.height); }

  bool bed_valid() const {
    const Vec3 b = bed();
    return b.allFinite() && b.minCoeff() > 0.0;
  }

  void check_intervals() {
    check_.positive("numerics.dem_time_step_s", p_.numerics.dem_time_step);
    check_.positive("numerics.cfd_time_step_s", p_.numerics.cfd_time_step);
    check_.non_negative("numerics.duration_s", p_.numerics.duration);
    check_.non_negative("settling.duration_s", p_.settling.duration);
    check_.positive("output.stats_interval_s", p_.output.stats_interval);
    check_.non_negative("output.snapshot_interval_s", p_.output.snapshot_interval);
    check_.non_negative("output.checkpoint_interval_s", p_.output.checkpoint_interval);
    check_step_count();
  }

  // The run counts its steps in 64-bit integers: a duration over the step beyond
  // kMaxDemSteps would wrap around (and means centuries of computing anyway).
  void check_step_count() {
    const double dt = p_.numerics.dem_time_step;
    if (!(std::isfinite(dt) && dt > 0.0)) return;
    const double settle = p_.settling.enabled ? p_.settling.duration : 0.0;
    for (const auto& [field, time] : {std::pair{"numerics.duration_s", p_.numerics.duration},
                                      std::pair{"settling.duration_s", settle}}) {
      if (std::isfinite(time) && time / dt > kMaxDemSteps)
        check_.fail(field, "over numerics.dem_time_step_s = " + format_number(dt) + " gives " +
                               format_approx(time / dt) + " steps, more than a run can count (" +
                               format_approx(kMaxDemSteps) + ")");
    }
  }

  // Builds the sphere inventory and checks the counts; n_particles_ stays −1 for a file.
  void collect_spheres() {
    const InsertionParams& in = p_.insertion;
    switch (in.kind) {
      case InsertionKind::kRandom: {
        long long total = 0;
        for (std::size_t i = 0; i < in.species.size(); ++i) {
          const SpeciesParams& s = in.species[i];
          const std::string base = index_field("particles.species", i);
          if (!check_.at_least(base + ".count", s.count, 0)) continue;
          total += s.count;
          if (s.count > 0) {
            spheres_.push_back({s.diameter, s.material, s.count, base + ".diameter_m"});
          }
        }
        if (total == 0) check_.fail("particles.species", "must hold at least one particle, got 0");
        n_particles_ = total;
        break;
      }
      case InsertionKind::kExplicit: {
        for (std::size_t i = 0; i < in.particles.size(); ++i) {
          const ExplicitParticle& q = in.particles[i];
          spheres_.push_back({q.diameter, q.material, 1,
                              index_field("particles.explicit_particles", i) + ".diameter_m"});
        }
        if (in.particles.empty()) {
          check_.fail("particles.explicit_particles", "must hold at least one particle, got 0");
        }
        n_particles_ = static_cast<long long>(in.particles.size());
        break;
      }
      case InsertionKind::kFile:
        n_particles_ = -1;
        break;
    }
    for (SphereGroup& g : spheres_) {
      const bool valid = std::isfinite(g.diameter) && g.diameter > 0.0 &&
                         material_exists(g.material) && p_.materials[g.material].density > 0.0;
      g.mass = valid ? p_.materials[g.material].density * kPi * std::pow(g.diameter, 3) / 6.0 : 0.0;
    }
  }

  void check_material_index(const std::string& field, int m) {
    if (material_exists(m)) return;
    if (p_.materials.empty()) {
      check_.fail(field, "refers to material " + std::to_string(m) + ", but there are none");
    } else {
      check_.fail(field, "must be a material index in [0, " +
                             std::to_string(p_.materials.size() - 1) + "], got " +
                             std::to_string(m));
    }
  }

  void check_materials() {
    if (p_.materials.empty()) check_.fail("materials", "must list at least one material");
    const InsertionParams& in = p_.insertion;
    if (in.kind == InsertionKind::kRandom) {
      for (std::size_t i = 0; i < in.species.size(); ++i) {
        check_material_index(index_field("particles.species", i) + ".material",
                             in.species[i].material);
      }
    } else if (in.kind == InsertionKind::kExplicit) {
      for (std::size_t i = 0; i < in.particles.size(); ++i) {
        check_material_index(index_field("particles.explicit_particles", i) + ".material",
                             in.particles[i].material);
      }
    } else {
      for (std::size_t i = 0; i < in.file_type_material.size(); ++i) {
        check_material_index(index_field("particles.file.type_material", i),
                             in.file_type_material[i]);
      }
    }
  }

  // A sphere must fit the bed; in the paper bed the 1 mm spheres exactly fill its thickness.
  void check_fit() {
    if (!bed_valid()) return;
    struct Limit {
      double length;
      const char* what;
      const char* field;
    };
    const std::array<Limit, 3> limits = {
        Limit{p_.geometry.thickness, "thickness", "geometry.thickness_m"},
        Limit{p_.geometry.width, "width", "geometry.width_m"},
        Limit{p_.geometry.height, "height", "geometry.height_m"}};
    for (const SphereGroup& g : spheres_) {
      if (!(g.diameter > 0.0)) continue;
      for (const Limit& l : limits) {
        if (g.diameter > l.length * (1.0 + kLengthSlack)) {
          check_.fail(g.field, std::string("must be at most the bed ") + l.what + " " + l.field +
                                   " = " + format_number(l.length) + " m, got " +
                                   format_number(g.diameter));
          break;
        }
      }
    }
  }

  bool inside_bed(const std::string& field, double value, double length) {
    if (std::isfinite(value) && value >= -kLengthSlack * length &&
        value <= length * (1.0 + kLengthSlack)) {
      return true;
    }
    check_.fail(field, "must be in [0, " + format_number(length) + "] (inside the bed), got " +
                           format_number(value));
    return false;
  }

  void check_region() {
    const InsertionParams& in = p_.insertion;
    if (in.kind != InsertionKind::kRandom || !bed_valid()) return;
    Vec3 lo = in.region_min;
    Vec3 hi = in.region_max;
    const bool whole_bed = lo.isZero(0.0) && hi.isZero(0.0);
    if (whole_bed) {
      lo = Vec3::Zero();
      hi = bed();
    } else {
      bool ok = true;
      for (int a = 0; a < 3; ++a) {
        const std::string min_field = std::string("particles.region.min_m.") + kAxis[a];
        const std::string max_field = std::string("particles.region.max_m.") + kAxis[a];
        const bool lo_ok = inside_bed(min_field, lo[a], bed()[a]);
        const bool hi_ok = inside_bed(max_field, hi[a], bed()[a]);
        if (lo_ok && hi_ok && lo[a] > hi[a]) {
          check_.fail(max_field, "must be >= " + min_field + " = " + format_number(lo[a]) +
                                     ", got " + format_number(hi[a]));
          ok = false;
        }
        ok = ok && lo_ok && hi_ok;
      }
      if (!ok) return;
    }
    const double region_volume = (hi - lo).prod();
    double solid_volume = 0.0;
    for (const SphereGroup& g : spheres_) {
      solid_volume += static_cast<double>(g.count) * kPi * std::pow(g.diameter, 3) / 6.0;
    }
    if (!(region_volume > 0.0) || !std::isfinite(solid_volume)) return;
    const double fraction = solid_volume / region_volume;
    const std::string field = "particles.species";
    if (fraction > kDensestPacking) {
      check_.fail(field, "must fill at most " + format_approx(100.0 * kDensestPacking, 2) +
                             "% of the insertion region (the densest packing), got " +
                             format_approx(100.0 * fraction) + "%");
    } else if (fraction > kInsertionFractionWarning) {
      warn(field, "fill " + format_approx(100.0 * fraction) +
                      "% of the insertion region; random placement may not find room for "
                      "every sphere above about " +
                      format_approx(100.0 * kInsertionFractionWarning) + "%");
    }
  }

  // The centres lie in the bed; overlaps with the walls and each other are checked where the
  // spheres are built (particles/placement_check.h).
  void check_explicit_positions() {
    const InsertionParams& in = p_.insertion;
    if (in.kind != InsertionKind::kExplicit || !bed_valid()) return;
    for (std::size_t i = 0; i < in.particles.size(); ++i) {
      const ExplicitParticle& q = in.particles[i];
      const std::string base = index_field("particles.explicit_particles", i) + ".position_m";
      for (int a = 0; a < 3; ++a) inside_bed(base + "." + kAxis[a], q.position[a], bed()[a]);
    }
  }

  bool any_wall() const {
    const WallsParams& w = p_.geometry.walls;
    return w.x_low || w.x_high || w.y_low || w.y_high || w.bottom;
  }

  // PHYSICS.md §2, §2a: the contact law's sub-models must exist and fit together; warn when
  // the shortest collision spans fewer than 20 steps, refuse above the law's stability limit.
  void check_time_step() {
    const std::string field = "numerics.dem_time_step_s";
    contact::LawChoice law;
    const std::vector<FieldError> law_errors = contact::choose_law(p_.contact, law);
    for (const FieldError& e : law_errors) check_.fail(e.field, e.message);
    if (!law_errors.empty()) return;
    const double dt = p_.numerics.dem_time_step;
    const double kn = p_.contact.normal_stiffness;
    const double e = p_.contact.restitution;
    if (p_.insertion.kind == InsertionKind::kFile) {
      warn(field,
           "not checked against the collision time: the particle sizes come from "
           "particles.file");
      return;
    }
    if (!(dt > 0.0) || !std::isfinite(dt) || !(kn > 0.0) || !std::isfinite(kn) || !(e > 0.0) ||
        !(e <= 1.0) || !materials_usable()) {
      return;
    }
    std::vector<const SphereGroup*> by_mass;
    for (const SphereGroup& g : spheres_) {
      if (g.mass > 0.0 && std::isfinite(g.mass) && g.material >= 0 &&
          g.material < static_cast<int>(p_.materials.size()))
        by_mass.push_back(&g);
    }
    if (by_mass.empty()) return;
    std::sort(by_mass.begin(), by_mass.end(),
              [](const SphereGroup* a, const SphereGroup* b) { return a->mass < b->mass; });
    const SphereGroup& lightest = *by_mass[0];
    const contact::CoefficientTable table = contact::make_coefficients(p_.contact, p_.materials);
    const MaterialParams& material = p_.materials[lightest.material];
    contact::CollisionInput in;
    in.impact_speed = p_.contact.expected_impact_speed;
    in.radius = 0.5 * lightest.diameter;
    in.density = material.density;
    in.poisson_ratio = material.poisson_ratio;
    in.shear_modulus = material.youngs_modulus / (2.0 * (1.0 + material.poisson_ratio));
    const contact::PairCoefficients* c = nullptr;
    std::string contact;
    if (lightest.count >= 2) {
      in.m_eff = 0.5 * lightest.mass;
      in.r_eff = 0.25 * lightest.diameter;
      c = &table.pair(lightest.material, lightest.material);
      contact = "two " + millimetres(lightest.diameter) + " spheres";
    } else if (by_mass.size() >= 2) {
      const SphereGroup& next = *by_mass[1];
      in.m_eff = lightest.mass * next.mass / (lightest.mass + next.mass);
      in.r_eff = 0.5 * lightest.diameter * next.diameter / (lightest.diameter + next.diameter);
      c = &table.pair(lightest.material, next.material);
      contact = "a " + millimetres(lightest.diameter) + " and a " + millimetres(next.diameter) +
                " sphere";
    } else if (any_wall()) {
      in.m_eff = lightest.mass;
      in.r_eff = in.radius;
      c = &table.wall(lightest.material);
      contact = "a " + millimetres(lightest.diameter) + " sphere on a wall";
    } else {
      return;  // one sphere and no walls: nothing ever collides
    }
    const contact::CollisionNumbers n = contact::collision_numbers(law, *c, in);
    const bool linear = p_.contact.normal_model == contact::LinearSpring::kName;
    const std::string coefficients =
        linear ? "kn = " + format_number(kn) + " N/m, m* = " + format_approx(in.m_eff) + " kg"
               : "E* = " + format_approx(c->e_star) + " Pa, R* = " + format_approx(in.r_eff) +
                     " m, m* = " + format_approx(in.m_eff) + " kg, impact speed " +
                     format_number(in.impact_speed) + " m/s";
    if (dt > n.stability_limit) {
      check_.fail(field, "must be at most the stability limit " + std::string(n.limit_name) +
                             " = " + format_approx(n.stability_limit) +
                             " s of the stiffest contact (" + contact + ", " + coefficients +
                             "), got " + format_number(dt));
    } else if (n.duration / dt < kMinStepsPerCollision) {
      warn(field,
           "resolves the shortest collision (" + contact + ", tc = " + format_approx(n.duration) +
               " s) in only " + format_approx(n.duration / dt) +
               " steps; at most tc/20 = " + format_approx(n.duration / kMinStepsPerCollision) +
               " s is advised, got " + format_number(dt));
    }
  }

  // The elastic constants the contact law reads are usable (to_params refuses bad ones).
  bool materials_usable() const {
    for (const MaterialParams& m : p_.materials)
      if (!(m.youngs_modulus > 0.0) || !(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5) ||
          !(m.density > 0.0))
        return false;
    return true;
  }

  void check_cfd_step() {
    const double dem = p_.numerics.dem_time_step;
    const double cfd = p_.numerics.cfd_time_step;
    if (!(dem > 0.0) || !(cfd > 0.0) || !std::isfinite(dem) || !std::isfinite(cfd)) return;
    const double ratio = cfd / dem;
    const double whole = std::round(ratio);
    if (whole >= 1.0 && std::abs(ratio - whole) <= 1e-9 * ratio) return;
    check_.fail("numerics.cfd_time_step_s",
                "must be a whole multiple of numerics.dem_time_step_s = " + format_number(dem) +
                    " s, got " + format_number(cfd) + " (" + format_approx(ratio) + " DEM steps)");
  }

  void check_glue_groups() {
    const auto& groups = p_.agglomerates.glue_groups;
    std::unordered_map<int, std::size_t> owner;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::string base = index_field("agglomerates.glue_groups", g) + ".particle_indices";
      if (groups[g].size() < 2) {
        check_.fail(base,
                    "must list at least 2 particles, got " + std::to_string(groups[g].size()));
      }
      for (std::size_t j = 0; j < groups[g].size(); ++j) {
        const int index = groups[g][j];
        const std::string field = index_field(base, j);
        if (index < 0) {
          check_.fail(field, "must be >= 0, got " + std::to_string(index));
          continue;
        }
        if (n_particles_ >= 0 && index >= n_particles_) {
          check_.fail(field, n_particles_ == 0 ? "refers to particle " + std::to_string(index) +
                                                     ", but the case has no particles"
                                               : "must be a particle index in [0, " +
                                                     std::to_string(n_particles_ - 1) + "], got " +
                                                     std::to_string(index));
          continue;
        }
        const auto [it, fresh] = owner.emplace(index, g);
        if (fresh) continue;
        check_.fail(field, it->second == g
                               ? "lists particle " + std::to_string(index) + " twice"
                               : "particle " + std::to_string(index) + " is already in " +
                                     index_field("agglomerates.glue_groups", it->second));
      }
    }
  }

  // The jet's orifice lies on the distributor and covers at least one cell's centre in x (and
  // in y more than one cell thick), or it would blow through nothing.
  void check_jet() {
    const InletJetParams& jet = p_.gas.jet;
    if (!p_.gas.enabled || !jet.enabled || !bed_valid() || !(jet.width > 0.0)) return;
    const auto covered = [&](double centre, int cells, double length) {
      for (int i = 0; i < cells; ++i)
        if (std::abs((i + 0.5) * length / cells - centre) <= 0.5 * jet.width) return true;
      return false;
    };
    const auto on_bed = [&](const char* field, double value, double length) {
      if (!(value >= 0.0 && value <= length)) {
        check_.fail(field, "must lie on the distributor, in [0, " + format_number(length) +
                               "] m, got " + format_number(value));
        return false;
      }
      return true;
    };
    const bool x_ok = on_bed("gas.jet.x_m", jet.x, p_.geometry.width);
    const bool three_d = p_.gas.cells_y > 1;
    const bool y_ok = !three_d || on_bed("gas.jet.y_m", jet.y, p_.geometry.thickness);
    if (!x_ok || !y_ok || p_.gas.cells_x < 1 || p_.gas.cells_y < 1) return;
    if (!covered(jet.x, p_.gas.cells_x, p_.geometry.width) ||
        (three_d && !covered(jet.y, p_.gas.cells_y, p_.geometry.thickness))) {
      check_.fail("gas.jet.width_m",
                  "covers no distributor cell's centre; widen the orifice "
                  "to at least one cell, got " +
                      format_number(jet.width));
    }
  }

  // Parts that are on but can do nothing, and a CFD grid too fine for the particles.
  void check_couplings() {
    if (p_.gas.enabled && bed_valid()) {
      double d_max = 0.0;
      for (const SphereGroup& g : spheres_) {
        if (std::isfinite(g.diameter)) d_max = std::max(d_max, g.diameter);
      }
      const bool three_d = p_.gas.cells_y > 1;
      const auto check_cells = [&](const char* field, int cells, double length, const char* dir) {
        if (cells < 1 || d_max <= 0.0) return;
        const double size = length / cells;
        if (three_d && size < kMinCellDiameters3D * d_max * (1.0 - kLengthSlack)) {
          check_.fail(field, "gives cells " + format_approx(size) + " m " + dir + ", less than " +
                                 format_approx(kMinCellDiameters3D) +
                                 " diameters of the largest sphere (" + format_number(d_max) +
                                 " m): on a grid more than one cell thick the voidage needs "
                                 "cells larger than the spheres; use fewer cells, got " +
                                 std::to_string(cells));
          return;
        }
        if (size < kMinCellDiameters * d_max * (1.0 - kLengthSlack)) {
          warn(field, "gives cells " + format_approx(size) + " m " + dir + ", less than " +
                          format_approx(kMinCellDiameters) + " diameters of the largest sphere (" +
                          format_number(d_max) + " m); the voidage will be noisy");
        }
      };
      check_cells("gas.cells_x", p_.gas.cells_x, p_.geometry.width, "wide");
      if (three_d) check_cells("gas.cells_y", p_.gas.cells_y, p_.geometry.thickness, "thick");
      check_cells("gas.cells_z", p_.gas.cells_z, p_.geometry.height, "high");
    }
    check_jet();
    if (p_.gas.enabled && p_.gas.cells_y > 1 &&
        p_.gas.voidage_model == VoidageModel::kMonolayer3D) {
      check_.fail("gas.voidage_model",
                  "VOIDAGE_MODEL_MONOLAYER_3D is the voidage of a bed one sphere thick and needs "
                  "gas.cells_y = 1, got gas.cells_y = " +
                      std::to_string(p_.gas.cells_y));
    }
    if (p_.gas.enabled && p_.gas.cells_y == 1 &&
        p_.gas.front_back_walls == SideWallCondition::kFreeSlip) {
      warn("gas.front_back_walls",
           "has no effect with gas.cells_y = 1: one cell thick, the plates exert no friction on "
           "the gas");
    }
    // Refused rather than ignored: a case that asks for it would silently run without it.
    if (p_.energy.contact_conduction) {
      check_.fail("energy.contact_conduction",
                  "is not implemented (PHYSICS.md §4: about 1e-6 W/K per contact against 5e-4 "
                  "W/K convective); leave it out or set it false, got true");
    }
    if (p_.energy.enabled && !p_.gas.enabled) {
      warn("energy.enabled",
           "has no effect while gas.enabled is false: the particles exchange "
           "heat only with the gas");
    }
    const bool no_gravity = !p_.gravity.enabled || p_.gravity.acceleration.isZero(0.0);
    if (p_.settling.enabled && p_.settling.duration > 0.0 && no_gravity) {
      warn("settling.enabled", "settles nothing while gravity is off");
    }
  }

  const CaseParams& p_;
  ValidationReport report_;
  FieldChecks check_;
  std::vector<SphereGroup> spheres_;
  long long n_particles_ = -1;
};

}  // namespace

CollisionTime collision_time(double kn, double e, double m_eff) {
  CollisionTime c;
  c.omega0 = std::sqrt(kn / m_eff);
  const double log_e = std::log(e);
  c.damping_ratio = std::abs(log_e) / std::sqrt(kPi * kPi + log_e * log_e);
  c.duration = kPi / (c.omega0 * std::sqrt(1.0 - c.damping_ratio * c.damping_ratio));
  return c;
}

ValidationReport validate(const CaseParams& params) { return Validator(params).run(); }

}  // namespace hotbed::params
