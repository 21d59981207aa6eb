#pragma once
// Cundall–Strack tangential spring with history and Coulomb limit (PHYSICS.md §2).
//
// Each step, for a contact with unit normal n (i → j) and tangential relative velocity v_t of
// the contact point [m/s]:
//   1. rotate the stored displacement δt [m] into the current tangent plane, keeping |δt|;
//   2. δt += v_t Δt;
//   3. trial force  f_t = −kt δt − η_t v_t  [N] (on i);
//   4. if kt|δt| > μ f_n,spring (f_n,spring = kn δ) the contact slides: f_t = −μ f_n,spring
//   δt/|δt|,
//      δt rescaled to μ f_n,spring / kt, and no tangential damping.
// Defaults kt = (2/7) kn, η_t = ½ η_n. The history is erased when the contact opens.
//
// Step 1 is shared by every tangential sub-model (tangent_rotation.h); steps 2–4 are the
// sub-model "linear_history" below, written once over the vector type so that sphere pairs
// (Vec3) and axis-aligned walls (the two tangential components) use the same code.

#include <cmath>
#include <string_view>

#include "hotbed/contact/collision_numbers.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/contact/tangent_rotation.h"
#include "hotbed/core/vec3.h"

namespace hotbed::contact {

struct TangentialCoefficients {
  double kt;     ///< [N/m]
  double eta_t;  ///< [kg/s]
  double mu;     ///< sliding friction [-]
};

/// shear/|shear| given |shear|² (> 0). Sphere pairs divide; the wall kernel multiplies by the
/// reciprocal, as each always has, so that both keep their results to the last bit.
template <typename V>
[[gnu::always_inline]] inline V unit(const V& shear, double shear2) {
  if constexpr (V::RowsAtCompileTime == 3) {
    return shear / std::sqrt(shear2);
  } else {
    return shear * (1.0 / std::sqrt(shear2));
  }
}

/// The tangential sub-model "linear_history": the stored history is the displacement δt [m].
struct LinearHistory {
  static constexpr std::string_view kName = "linear_history";
  static constexpr bool kNeedsLinearSpring = true;  ///< kt is a fraction of kn

  [[gnu::always_inline]] static double stiffness(const PairCoefficients& c, double /*overlap*/,
                                                 double /*r_eff*/) {
    return c.kt;
  }
  /// Steps 2–4: updates the displacement `shear` (already in the tangent plane) and returns the
  /// tangential force on i [N]; kt [N/m], eta_t [kg/s], limit = μ f_n,spring [N].
  template <typename V>
  [[gnu::always_inline]] static V force(double kt, double eta_t, double limit, const V& v_t,
                                        double dt, V& shear) {
    shear += v_t * dt;
    // Compared squared: the square root is only needed when the contact slides.
    const double shear2 = shear.squaredNorm();
    if (kt * kt * shear2 > limit * limit) {
      const V direction = unit(shear, shear2);
      shear = direction * (limit / kt);
      return -limit * direction;
    }
    return -kt * shear - eta_t * v_t;
  }
};

/// Updates the stored displacement `shear` in place and returns the tangential force on i [N].
inline Vec3 tangential_force(const TangentialCoefficients& c, const Vec3& n, const Vec3& v_t,
                             double f_n_spring, double dt, Vec3& shear) {
  rotate_into_tangent_plane(n, shear);
  return LinearHistory::force(c.kt, c.eta_t, c.mu * f_n_spring, v_t, dt, shear);
}

}  // namespace hotbed::contact
