#pragma once
// Solid (sinter) bridges grown by viscous flow: Frenkel's neck growth and the paper's
// cohesion/repulsion judgement (PHYSICS.md §5; paper Eqs. 3–7).
//
//   x²        = 3 γ r t / (2 μ_p)          neck radius² after a time t at constant T [m²] (Eq. 3)
//   μ_p(T)    = μ0 exp(Es / (R T))         particle viscosity [Pa s]
//   dx²/dt    = 3 γ r / (2 μ_p(T(t)))      the rate form, integrated per DEM step:
//   x²       += 3 γ r Δt / (2 μ_p(T_hot))  if T_hot > T_soft;  x ≤ x_cap = neck_cap · r_min
//   f_coh     = π x² σ                     bridge cohesion, attractive along the normal [N]
//   f_rep,max = kn δmax                    largest spring repulsion of the contact [N]
//   sintered  ⇔ f_coh > f_rep,max
//
// Symbols: T_hot = max(T_i, T_j) [K], T_soft softening temperature [K], γ surface tension
// [N/m], σ tensile strength [Pa], μ0 [Pa s], Es activation energy [J/mol], R gas constant
// [J/(mol K)], Δt DEM step [s], kn normal stiffness [N/m], δmax largest overlap of the contact
// [m], r bridge radius [m] (below).
//
// Bridge radius r (params::BridgeRadius):
//  - kReduced (default, the paper's choice): r = r_i r_j / (r_i + r_j).
//  - kParticle (Frenkel's form): r = 2 r_i r_j / (r_i + r_j), the harmonic mean. This is the
//    choice of this code for unequal spheres: for equal spheres it is Frenkel's particle radius
//    a, and it is what Frenkel's energy balance gives for two unequal spheres with his own
//    assumptions — each sphere i flattens by h_i = x²/(2 r_i) at the uniform strain rate
//    ḣ_i/r_i, so the dissipation goes as μ x² ẋ² (1/r_i + 1/r_j) while the surface lost
//    (π x² per cap) does not depend on the radii; hence x² ∝ 1/(1/r_i + 1/r_j). min(r_i, r_j)
//    would also give a for equal spheres but has no such derivation and a kink at r_i = r_j.
//    With this form the two switches differ by exactly a factor 2 in r (and in x²).
//
// The rate form equals Eq. 3 at constant T and integrates Eq. 3's rate exactly as T varies,
// up to the step's sampling of T (first order in Δt: a relative error ≈ Δt/2 · d ln μ_p⁻¹/dt,
// below 1e-6 for Δt = 5e-7 s and the few K/s the particles heat by).
//
// Validity: Newtonian viscous sintering of amorphous spheres in the early stage (x ≪ r, hence
// the cap, default x ≤ 0.3 r_min); T > 0; r_i, r_j > 0 (sphere–sphere pairs). Defaults for PE
// (PHYSICS.md §5, reconstructed): μ0 = 9.18e-17 Pa s, Es = 162.4 kJ/mol, giving μ_p ≈ 4.9e6,
// 1.25e6, 3.4e5, 1.0e5 Pa s at 100, 110, 120, 130 °C.
// References: J. Frenkel, J. Phys. (USSR) 9 (1945) 385 (viscous sintering); the reference
// study's Eqs. 3–7 as PHYSICS.md §5 gives them.

#include <algorithm>
#include <cmath>

#include "hotbed/core/constants.h"
#include "hotbed/params/case_params.h"

namespace hotbed::bridges {

/// The material data a bridge needs (SI; one per material, or the pair's when materials differ).
struct BridgeMaterial {
  double tensile_strength;       ///< σ [Pa]
  double surface_tension;        ///< γ [N/m]
  double softening_temperature;  ///< T_soft [K]; necks grow only strictly above it
  double viscosity_prefactor;    ///< μ0 [Pa s]
  double activation_energy;      ///< Es [J/mol]
};

/// The bridge data of a case material.
inline BridgeMaterial make_bridge_material(const params::MaterialParams& m) {
  return BridgeMaterial{m.tensile_strength, m.surface_tension, m.softening_temperature,
                        m.viscosity_prefactor, m.activation_energy};
}

/// Particle viscosity μ_p = μ0 exp(Es/(R T)) [Pa s]; T [K] > 0, mu0 [Pa s], es [J/mol].
inline double particle_viscosity(double temperature, double mu0, double es) {
  return mu0 * std::exp(es / (kGasConstant * temperature));
}

/// Bridge radius r [m] of spheres with radii r_i, r_j [m]: the reduced radius
/// r_i r_j/(r_i + r_j) or, for kParticle, the harmonic mean 2 r_i r_j/(r_i + r_j) (Frenkel's
/// particle radius for equal spheres; see the header comment).
inline double bridge_radius(double r_i, double r_j, params::BridgeRadius form) {
  const double reduced = r_i * r_j / (r_i + r_j);
  return form == params::BridgeRadius::kParticle ? 2.0 * reduced : reduced;
}

/// Largest neck radius x_cap = neck_cap · min(r_i, r_j) [m] (params::BridgeParams::neck_cap).
inline double neck_cap_radius(double r_i, double r_j, double neck_cap) {
  return neck_cap * std::min(r_i, r_j);
}

/// exp(−Es/(R T)) [-], T [K] > 0: the temperature factor of the neck growth (μ0/μ_p). The
/// engine keeps it per sphere and refreshes it when the sphere's temperature changes, so a
/// contact reads it instead of evaluating an exponential each step (sim/bridge_contacts.h).
inline double growth_factor(double temperature, const BridgeMaterial& m) {
  return std::exp(-m.activation_energy / (kGasConstant * temperature));
}

/// Neck growth rate dx²/dt = 3 γ r/(2 μ_p(T)) [m²/s] above T_soft, 0 at or below it, from the
/// factor growth_factor(T, m): 3 γ r/(2 μ0) · exp(−Es/(R T)), which cannot overflow.
inline double neck_growth_rate(double temperature, double r, const BridgeMaterial& m,
                               double factor) {
  if (!(temperature > m.softening_temperature)) return 0.0;
  return 1.5 * m.surface_tension * r / m.viscosity_prefactor * factor;
}

/// Neck growth rate dx²/dt [m²/s] at temperature T [K] (the factor evaluated here).
inline double neck_growth_rate(double temperature, double r, const BridgeMaterial& m) {
  return neck_growth_rate(temperature, r, m, growth_factor(temperature, m));
}

/// One DEM step of neck growth: returns x² + 3 γ r Δt/(2 μ_p(T_hot)) [m²] when T_hot > T_soft,
/// limited to cap_x² (cap_x [m], e.g. neck_cap_radius()); x² unchanged otherwise.
/// x2 [m²], t_hot = max(T_i, T_j) [K], dt [s], r bridge radius [m], factor =
/// growth_factor(t_hot, m).
inline double grow_neck(double x2, double t_hot, double dt, double r, const BridgeMaterial& m,
                        double cap_x, double factor) {
  if (!(t_hot > m.softening_temperature)) return x2;
  return std::min(x2 + neck_growth_rate(t_hot, r, m, factor) * dt, cap_x * cap_x);
}

/// As above, the factor evaluated here.
inline double grow_neck(double x2, double t_hot, double dt, double r, const BridgeMaterial& m,
                        double cap_x) {
  return grow_neck(x2, t_hot, dt, r, m, cap_x, growth_factor(t_hot, m));
}

/// Bridge cohesion f_coh = π x² σ [N], attractive along the normal; x2 [m²], sigma [Pa].
inline double cohesion_force(double x2, double sigma) { return kPi * x2 * sigma; }

/// Largest repulsion of the contact f_rep,max = kn δmax [N]; kn [N/m], delta_max [m].
inline double repulsion_limit(double kn, double delta_max) { return kn * delta_max; }

/// The judgement of Eq. 7: the pair sinters when f_coh > f_rep,max (strictly); forces [N].
inline bool sinters(double f_coh, double f_rep_max) { return f_coh > f_rep_max; }

}  // namespace hotbed::bridges
