#pragma once
// Coefficients of the sphere–sphere and sphere–wall contact law, derived once from the case
// (PHYSICS.md §2). Per contact only the reduced mass varies: η_n = damping_per_sqrt_mass √m*,
// η_t = tangential_damping_ratio · η_n.

#include "hotbed/contact/normal_spring_dashpot.h"
#include "hotbed/params/case_params.h"

namespace hotbed::contact {

struct ContactModel {
  double kn = 0.0;                        ///< [N/m]
  double damping_per_sqrt_mass = 0.0;     ///< [√(N/m)] so that η_n = this · √m* [kg/s]
  double kt = 0.0;                        ///< [N/m]
  double tangential_damping_ratio = 0.0;  ///< η_t / η_n
  double friction = 0.0;                  ///< μ, sphere–sphere
  double wall_friction = 0.0;             ///< μ, sphere–wall
};

inline ContactModel make_contact_model(const params::ContactParams& p) {
  ContactModel m;
  m.kn = p.normal_stiffness;
  m.damping_per_sqrt_mass = damping_per_sqrt_mass(p.normal_stiffness, p.restitution);
  m.kt = p.tangential_stiffness_ratio * p.normal_stiffness;
  m.tangential_damping_ratio = p.tangential_damping_ratio;
  m.friction = p.friction;
  m.wall_friction = p.wall_friction;
  return m;
}

}  // namespace hotbed::contact
