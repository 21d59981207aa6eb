#pragma once
// Mindlin no-slip tangential contact with Coulomb limit (PHYSICS.md §2a; Mindlin 1949; the
// incremental form of Di Renzo & Di Maio 2004, as LAMMPS' `tangential mindlin`).
//
//   S_t = 8 G* √(R* δ)                              tangential stiffness [N/m]
//   f_s += −S_t v_t Δt                              the stored elastic tangential force [N]
//   |f_s| > μ f_n,spring → f_s = μ f_n,spring f_s/|f_s|, f_t = f_s   (sliding, no dashpot)
//   otherwise              f_t = f_s − η_t v_t
//   1/G* = 2(2−ν_i)(1+ν_i)/E_i + 2(2−ν_j)(1+ν_j)/E_j,  R* as for the Hertz normal
//
// The history of this sub-model is the elastic force f_s itself, rotated into the tangent
// plane each step like the linear displacement (tangent_rotation.h). Valid with any normal
// sub-model; the stiffness follows the current overlap, so unloading needs no correction here
// (the Coulomb cap bounds the stored force).

#include <cmath>
#include <string_view>

#include "hotbed/contact/pair_coefficients.h"

namespace hotbed::contact {

struct MindlinHistory {
  static constexpr std::string_view kName = "mindlin";
  static constexpr bool kNeedsLinearSpring = false;

  [[gnu::always_inline]] static double stiffness(const PairCoefficients& c, double overlap,
                                                 double r_eff) {
    return 8.0 * c.g_star * std::sqrt(r_eff * overlap);
  }
  /// Updates the stored elastic force `stored` [N] and returns the tangential force on i [N];
  /// s_t [N/m], eta_t [kg/s], limit = μ f_n,spring [N].
  template <typename V>
  [[gnu::always_inline]] static V force(double s_t, double eta_t, double limit, const V& v_t,
                                        double dt, V& stored) {
    stored -= (s_t * dt) * v_t;
    const double stored2 = stored.squaredNorm();
    if (stored2 > limit * limit) {
      stored *= limit / std::sqrt(stored2);
      return stored;
    }
    return stored - eta_t * v_t;
  }
};

}  // namespace hotbed::contact
