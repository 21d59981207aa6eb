#pragma once
// Hertz normal contact (PHYSICS.md §2a; Hertz 1882; Johnson, Contact Mechanics, 1985, §4.2).
//
//   f_n = (4/3) E* √R* δ^{3/2}                       elastic repulsion on i along −n [N]
//   S_n = ∂f_n/∂δ = 2 E* √(R* δ)                      contact stiffness [N/m]
//   1/E* = (1−ν_i²)/E_i + (1−ν_j²)/E_j               [Pa]  (wall: E, ν of the wall)
//   R*  = R_i R_j/(R_i + R_j)                        [m]   (wall: R* = R_i)
//   t_c = 2.868 (m*² / (R* E*² v_n))^{1/5}            undamped contact time at impact speed v_n
//   T_R = π R √(ρ/G) / (0.1631 ν + 0.8766)           Rayleigh time of the smallest sphere [s]
//
// Stability: the DEM step must stay below 0.2 T_R (Rayleigh waves cross the sphere), and a
// collision should span 20 steps at the largest expected impact speed. Valid for small
// elastic overlaps δ ≪ R*; no adhesion (bridges add it elsewhere).

#include <cmath>
#include <string_view>

#include "hotbed/contact/collision_numbers.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/core/constants.h"

namespace hotbed::contact {

/// 1/E* of two materials (Young's moduli [Pa], Poisson ratios [-]).
inline double effective_youngs_modulus(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / ((1.0 - nu_i * nu_i) / e_i + (1.0 - nu_j * nu_j) / e_j);
}

/// G* of two materials: 1/G* = 2(2−ν_i)(1+ν_i)/E_i + 2(2−ν_j)(1+ν_j)/E_j [Pa].
inline double effective_shear_modulus(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / (2.0 * (2.0 - nu_i) * (1.0 + nu_i) / e_i + 2.0 * (2.0 - nu_j) * (1.0 + nu_j) / e_j);
}

/// Undamped Hertz contact time [s] for reduced mass m* [kg], radius R* [m], E* [Pa] and
/// impact speed v_n [m/s].
inline double hertz_contact_time(double m_eff, double r_eff, double e_star, double v_n) {
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v_n), 0.2);
}

/// Rayleigh time [s] of a sphere of radius R [m], density ρ [kg/m³], shear modulus G [Pa] and
/// Poisson ratio ν.
inline double rayleigh_time(double radius, double density, double shear_modulus, double nu) {
  return kPi * radius * std::sqrt(density / shear_modulus) / (0.1631 * nu + 0.8766);
}

/// The normal sub-model "hertz".
struct HertzSpring {
  static constexpr std::string_view kName = "hertz";
  static constexpr double kRayleighFraction = 0.2;

  [[gnu::always_inline]] static NormalSpring spring(const PairCoefficients& c, double overlap,
                                                    double r_eff) {
    const double root = std::sqrt(r_eff * overlap);
    return {(4.0 / 3.0) * c.e_star * root * overlap, 2.0 * c.e_star * root};
  }
  static double force_at(const PairCoefficients& c, double overlap, double r_eff) {
    return spring(c, overlap, r_eff).force;
  }
  /// The overlap [m] at which the spring alone carries f_n(δ) − f_pull (never negative).
  static double elastic_overlap(const PairCoefficients& c, double overlap, double f_pull,
                                double r_eff) {
    const double load = spring(c, overlap, r_eff).force - f_pull;
    if (!(load > 0.0)) return 0.0;
    return std::cbrt(std::pow(3.0 * load / (4.0 * c.e_star * std::sqrt(r_eff)), 2.0));
  }
  static CollisionNumbers collision(const PairCoefficients& c, const CollisionInput& in) {
    return {hertz_contact_time(in.m_eff, in.r_eff, c.e_star, in.impact_speed),
            kRayleighFraction *
                rayleigh_time(in.radius, in.density, in.shear_modulus, in.poisson_ratio),
            "0.2 of the Rayleigh time"};
  }
};

}  // namespace hotbed::contact
