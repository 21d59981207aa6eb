#pragma once
// Linear spring-dashpot normal contact (PHYSICS.md §2; Cundall & Strack 1979; paper Table 1).
//
//   f_n = −kn δ n − η_n (v_r · n) n                       force on sphere i [N]
//   η_n = 2 √(m* kn) |ln e| / √(π² + ln² e)               [kg/s]
//   m*  = m_i m_j / (m_i + m_j)  (sphere–wall: m* = m_i)  [kg]
//
// δ [m] overlap (> 0 in contact), n the unit vector from i towards j (or the wall),
// v_r = v_i − v_j [m/s]. With this damping the restitution of a binary collision is exactly e
// when the contact ends at δ = 0, and the contact lasts tc = π / √(ω0² − (η_n/2m*)²),
// ω0 = √(kn/m*). Valid for kn, e ∈ (0, 1]; no cohesion (bridges add it elsewhere).

#include <cmath>
#include <string_view>

#include "hotbed/contact/collision_numbers.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/core/constants.h"

namespace hotbed::contact {

/// √(kn) · 2|ln e|/√(π² + ln² e): multiply by √m* to get η_n [kg/s].
inline double damping_per_sqrt_mass(double kn, double restitution) {
  const double log_e = std::log(restitution);
  return 2.0 * std::sqrt(kn) * std::abs(log_e) / std::sqrt(kPi * kPi + log_e * log_e);
}

/// Damping ratio ζ = |ln e|/√(π² + ln² e) (0.0335 for e = 0.9).
inline double damping_ratio(double restitution) {
  const double log_e = std::log(restitution);
  return std::abs(log_e) / std::sqrt(kPi * kPi + log_e * log_e);
}

/// Reduced mass m* [kg] of two spheres.
inline double reduced_mass(double m_i, double m_j) { return m_i * m_j / (m_i + m_j); }

/// Duration [s] of a linear spring-dashpot contact with reduced mass m*.
inline double collision_time(double kn, double restitution, double m_eff) {
  const double omega0 = std::sqrt(kn / m_eff);
  const double zeta = damping_ratio(restitution);
  return kPi / (omega0 * std::sqrt(1.0 - zeta * zeta));
}

/// Magnitude along −n of the normal force on i [N]: kn δ + η_n v_n, v_n = (v_i − v_j)·n.
inline double normal_force(double kn, double eta_n, double overlap, double v_n) {
  return kn * overlap + eta_n * v_n;
}

/// The normal sub-model of the linear law (registry keyword "linear"): spring force kn δ with the
/// constant stiffness kn, for any damping and tangential sub-model.
struct LinearSpring {
  static constexpr std::string_view kName = "linear";

  /// Elastic repulsion [N] and stiffness [N/m] at overlap δ [m] (r_eff unused).
  [[gnu::always_inline]] static NormalSpring spring(const PairCoefficients& c, double overlap,
                                                    double /*r_eff*/) {
    return {c.kn * overlap, c.kn};
  }
  /// Elastic repulsion [N] at overlap δ [m]: f_rep,max = kn δmax for the bridges.
  static double force_at(const PairCoefficients& c, double overlap, double /*r_eff*/) {
    return c.kn * overlap;
  }
  /// The overlap [m] the contact's load alone makes when a pull f_pull [N] (the bridge's)
  /// adds to it: δ − f_pull/kn, never negative.
  static double elastic_overlap(const PairCoefficients& c, double overlap, double f_pull,
                                double /*r_eff*/) {
    const double pulled_in = f_pull / c.kn;
    return overlap > pulled_in ? overlap - pulled_in : 0.0;
  }
  /// Contact duration with the damping of restitution e, and the stability limit 2/ω0.
  static CollisionNumbers collision(const PairCoefficients& c, const CollisionInput& in) {
    const double omega0 = std::sqrt(c.kn / in.m_eff);
    const double zeta = damping_ratio(c.restitution);
    return {kPi / (omega0 * std::sqrt(1.0 - zeta * zeta)), 2.0 / omega0, "2/ω0"};
  }
};

}  // namespace hotbed::contact
