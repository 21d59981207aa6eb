#pragma once
// What every normal sub-model returns to the pair loop, the bridges and the time-step check.

namespace hotbed::contact {

/// Elastic part of the normal contact at one overlap.
struct NormalSpring {
  double force;      ///< elastic repulsion along −n on sphere i [N], ≥ 0
  double stiffness;  ///< contact stiffness S_n = ∂f/∂δ [N/m], for the damping
};

/// The contact whose collision numbers are asked for (the lightest pair of a case).
struct CollisionInput {
  double m_eff = 0.0;         ///< reduced mass m* [kg]
  double r_eff = 0.0;         ///< reduced radius R* [m] (wall: the sphere's radius)
  double impact_speed = 1.0;  ///< normal approach speed [m/s] (Hertz: t_c depends on it)
  // The smallest sphere of the case, for limits that depend on one sphere (Rayleigh time):
  double radius = 0.0;         ///< [m]
  double density = 0.0;        ///< [kg/m³]
  double shear_modulus = 0.0;  ///< G [Pa]
  double poisson_ratio = 0.0;  ///< ν [-]
};

/// Duration of the collision and the largest stable DEM step for it.
struct CollisionNumbers {
  double duration;         ///< contact time t_c [s]
  double stability_limit;  ///< largest stable Δt [s]
  const char* limit_name;  ///< how the limit is defined, for messages ("2/ω0")
};

}  // namespace hotbed::contact
