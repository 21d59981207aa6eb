#pragma once
// Builds the coefficient table of a run once from the case (PHYSICS.md §2, §2a): every pair of
// materials, and every material against the walls. Linear coefficients from ContactParams
// (kn, e, kt/kn, η_t/η_n; the same for every pair, as the paper has one material); Hertz–Mindlin
// moduli from each material's E and ν (walls: contact.wall_youngs_modulus_pa and
// wall_poisson_ratio, or the sphere's own material); the Tsuji factor from e.

#include <vector>

#include "hotbed/contact/damping_models.h"
#include "hotbed/contact/normal_hertz.h"
#include "hotbed/contact/normal_spring_dashpot.h"
#include "hotbed/contact/pair_coefficients.h"
#include "hotbed/params/case_params.h"

namespace hotbed::contact {

/// The coefficients of materials a and b (E [Pa], ν [-] of each) with sliding friction μ.
inline PairCoefficients pair_coefficients(const params::ContactParams& p, double e_a, double nu_a,
                                          double e_b, double nu_b, double friction) {
  PairCoefficients c;
  c.kn = p.normal_stiffness;
  c.kt = p.tangential_stiffness_ratio * p.normal_stiffness;
  c.damping_per_sqrt_mass = damping_per_sqrt_mass(p.normal_stiffness, p.restitution);
  c.tangential_damping_ratio = p.tangential_damping_ratio;
  c.e_star = effective_youngs_modulus(e_a, nu_a, e_b, nu_b);
  c.g_star = effective_shear_modulus(e_a, nu_a, e_b, nu_b);
  c.tsuji_damping = tsuji_damping_factor(p.restitution);
  c.friction = friction;
  c.restitution = p.restitution;
  return c;
}

inline CoefficientTable make_coefficients(const params::ContactParams& p,
                                          const std::vector<params::MaterialParams>& materials) {
  const int n = static_cast<int>(materials.size());
  CoefficientTable table(n);
  for (int a = 0; a < n; ++a) {
    const params::MaterialParams& ma = materials[a];
    for (int b = a; b < n; ++b) {
      const params::MaterialParams& mb = materials[b];
      table.set_pair(a, b,
                     pair_coefficients(p, ma.youngs_modulus, ma.poisson_ratio, mb.youngs_modulus,
                                       mb.poisson_ratio, p.friction));
    }
    table.set_wall(
        a, pair_coefficients(p, ma.youngs_modulus, ma.poisson_ratio,
                             p.wall_youngs_modulus.value_or(ma.youngs_modulus),
                             p.wall_poisson_ratio.value_or(ma.poisson_ratio), p.wall_friction));
  }
  return table;
}

}  // namespace hotbed::contact
