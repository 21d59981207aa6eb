#pragma once
// The paper's linear law (PHYSICS.md §2) with one set of coefficients for every contact, as the
// case's ContactParams give it. Per contact only the reduced mass varies: η_n =
// damping_per_sqrt_mass √m*, η_t = tangential_damping_ratio · η_n. The engine itself uses the
// per-material-pair table of contact_law_builder.h; this global form serves the closed-form
// helpers and tests.

#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/damping_models.h"
#include "hotbed/contact/normal_spring_dashpot.h"
#include "hotbed/contact/tangential_history.h"
#include "hotbed/params/case_params.h"

namespace hotbed::contact {

/// Linear spring, linear damping from restitution, linear tangential history: the default law.
using PaperLinearLaw = ContactLaw<LinearSpring, LinearDamping, LinearHistory>;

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

/// The linear law's coefficients of `m` with sliding friction μ = friction.
inline PairCoefficients linear_coefficients(const ContactModel& m, double friction) {
  PairCoefficients c;
  c.kn = m.kn;
  c.kt = m.kt;
  c.damping_per_sqrt_mass = m.damping_per_sqrt_mass;
  c.tangential_damping_ratio = m.tangential_damping_ratio;
  c.friction = friction;
  return c;
}

}  // namespace hotbed::contact
