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

#include <cmath>

#include "hotbed/core/vec3.h"

namespace hotbed::contact {

struct TangentialCoefficients {
  double kt;     ///< [N/m]
  double eta_t;  ///< [kg/s]
  double mu;     ///< sliding friction [-]
};

/// Updates the stored displacement `shear` in place and returns the tangential force on i [N].
inline Vec3 tangential_force(const TangentialCoefficients& c, const Vec3& n, const Vec3& v_t,
                             double f_n_spring, double dt, Vec3& shear) {
  // 1. Project onto the tangent plane and restore the length lost by the projection:
  //    factor √(l²/p²) = (1 − x)^(−½), x = (δt·n)²/l². The normal turns little in one step, so
  //    x is tiny and the series 1 + x/2 + 3x²/8 is exact to round-off below x = 1e-5.
  const double length2 = shear.squaredNorm();
  if (length2 > 0.0) {
    const double along_n = shear.dot(n);
    shear -= along_n * n;
    const double x = along_n * along_n / length2;
    if (x < 1e-5) {
      shear *= 1.0 + x * (0.5 + 0.375 * x);
    } else {
      const double projected2 = shear.squaredNorm();
      if (projected2 > 0.0) shear *= std::sqrt(length2 / projected2);
    }
  }
  // 2. Accumulate the tangential displacement of the contact point.
  shear += v_t * dt;
  // 3.–4. Spring-dashpot trial force, limited by Coulomb friction on the spring force.
  // Compared squared: the square root is only needed when the contact slides.
  const double shear2 = shear.squaredNorm();
  const double limit = c.mu * f_n_spring;
  if (c.kt * c.kt * shear2 > limit * limit) {
    const Vec3 direction = shear / std::sqrt(shear2);
    shear = direction * (limit / c.kt);
    return -limit * direction;
  }
  return -c.kt * shear - c.eta_t * v_t;
}

}  // namespace hotbed::contact
