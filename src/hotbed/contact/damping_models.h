#pragma once
// Damping sub-models: the dashpots of the normal and tangential contact, from the restitution
// coefficient e (PHYSICS.md §2, §2a). S_n, S_t the contact stiffnesses [N/m], m* [kg].
//
//   "linear" (paper Table 1):  η_n = 2 √(m* kn) |ln e| / √(π² + ln² e),  η_t = (η_t/η_n) η_n
//                              exact restitution e for the linear spring; needs normal "linear"
//   "tsuji" (Tsuji et al. 1992, in the form of PHYSICS.md §2a):
//                              β = ln e / √(ln² e + π²)
//                              η_n = 2 √(5/6) |β| √(S_n m*),  η_t = 2 √(5/6) |β| √(S_t m*)
//                              restitution close to e, not exact (measured in the tests)
//
// Both return dashpot coefficients [kg/s]; the kernels apply them against the motion. What
// does not change while a pair stays in the neighbour list, pair_constant(c, m*), is computed
// at the list build and kept per entry (η_n itself for "linear", m* for "tsuji"), so the
// pair loop reads one number instead of two masses, a division and a square root.

#include <cmath>
#include <string_view>

#include "hotbed/contact/collision_numbers.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/core/constants.h"

namespace hotbed::contact {

/// 2 √(5/6) |β| with β = ln e / √(ln² e + π²) (0 for e = 1).
inline double tsuji_damping_factor(double restitution) {
  const double log_e = std::log(restitution);
  return 2.0 * std::sqrt(5.0 / 6.0) * std::abs(log_e) / std::sqrt(log_e * log_e + kPi * kPi);
}

struct LinearDamping {
  static constexpr std::string_view kName = "linear";
  static constexpr bool kNeedsLinearSpring = true;  ///< its coefficient is built from kn

  /// η_n = damping_per_sqrt_mass √m* [kg/s]: the whole dashpot is constant per pair.
  static double pair_constant(const PairCoefficients& c, double m_eff) {
    return c.damping_per_sqrt_mass * std::sqrt(m_eff);
  }
  [[gnu::always_inline]] static double normal(const PairCoefficients&, const NormalSpring&,
                                              double eta_n) {
    return eta_n;
  }
  [[gnu::always_inline]] static double tangential(const PairCoefficients& c, double eta_n,
                                                  double /*s_t*/, double /*constant*/) {
    return c.tangential_damping_ratio * eta_n;
  }
};

struct TsujiDamping {
  static constexpr std::string_view kName = "tsuji";
  static constexpr bool kNeedsLinearSpring = false;

  /// m* [kg]: the stiffness changes with the overlap, the mass does not.
  static double pair_constant(const PairCoefficients&, double m_eff) { return m_eff; }
  [[gnu::always_inline]] static double normal(const PairCoefficients& c, const NormalSpring& s,
                                              double m_eff) {
    return c.tsuji_damping * std::sqrt(s.stiffness * m_eff);
  }
  [[gnu::always_inline]] static double tangential(const PairCoefficients& c, double /*eta_n*/,
                                                  double s_t, double m_eff) {
    return c.tsuji_damping * std::sqrt(s_t * m_eff);
  }
};

}  // namespace hotbed::contact
