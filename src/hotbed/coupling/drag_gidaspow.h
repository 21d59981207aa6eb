#pragma once
// Gas–particle drag of Gidaspow (1994) with the Huilin–Gidaspow (2003) blend (PHYSICS.md §3;
// paper Table 1). Model-B form: the particles feel drag only, no pressure-gradient force.
//
//   Ergun (ε < 0.8):
//     β_E  = 150 (1−ε)² μ/(ε² d²) + 1.75 ρ (1−ε) |U−V| / (ε d)
//   Wen–Yu (ε ≥ 0.8):
//     β_WY = (3/4) C_D ρ (1−ε) |U−V| ε^(−2.65) / d
//     C_D  = 24 (1 + 0.15 Re^0.687) / Re  (Re < 1000),  0.44  (Re ≥ 1000)
//     Re   = ρ d ε |U−V| / μ
//   Huilin–Gidaspow blend:
//     φ = arctan(262.5 (ε − 0.8))/π + ½,   β = (1−φ) β_E + φ β_WY
//   force on one sphere:
//     f = β V_p (U − V) / (1−ε)                                              [N]
//
// Symbols: ε voidage [-], U interstitial gas velocity [m/s], V sphere velocity [m/s],
// |U−V| = slip [m/s] (a magnitude), d sphere diameter [m], ρ gas density [kg/m³], μ gas
// viscosity [Pa s], V_p sphere volume [m³], β [kg/(m³ s)].
//
// Guards, so that every kernel is finite for ε ∈ (0, 1], slip ≥ 0, d > 0:
//  - C_D |U−V| is evaluated as 24 μ/(ρ d ε) (1 + 0.15 Re^0.687) for Re < 1000, the form in
//    which the 1/Re is cancelled analytically: slip = 0 gives the Stokes limit 24 μ/(ρ d ε),
//    not 0/0.
//  - Both branches carry a factor (1−ε); the force uses γ = β/(1−ε) with that factor
//    cancelled analytically ("*_per_solid_fraction" kernels), so a lone particle (ε = 1)
//    feels the finite Wen–Yu drag  f = (3/4) C_D ρ |U−V| ε^(−2.65)/d · V_p (U−V).
//  - The caller clamps ε to [voidage_floor, 1] before calling (drag_model.h does it); the
//    deposited ε may be outside that range.
//
// Validity: Ergun for dense beds (ε ≲ 0.8), Wen–Yu for dilute suspensions; plain Gidaspow
// jumps at ε = 0.8 (β ratio up to ≈ 1.5), the blend removes the jump.
// References: D. Gidaspow, Multiphase Flow and Fluidization (1994), ch. 5; C.Y. Wen & Y.H. Yu,
// Chem. Eng. Prog. Symp. Ser. 62 (1966) 100; L. Huilin, D. Gidaspow, Chem. Eng. Sci. 58 (2003)
// 3777.

#include <cmath>

#include "hotbed/core/constants.h"
#include "hotbed/core/vec3.h"

namespace hotbed::coupling {

/// Voidage at which plain Gidaspow switches from Ergun to Wen–Yu [-].
inline constexpr double kGidaspowSwitchVoidage = 0.8;
/// Reynolds number above which C_D is the constant 0.44 [-].
inline constexpr double kWenYuNewtonReynolds = 1000.0;

/// Particle Reynolds number Re = ρ d ε |slip| / μ [-].
inline double particle_reynolds(double eps, double slip, double d, double rho, double mu) {
  return rho * d * eps * std::abs(slip) / mu;
}

/// Single-sphere drag coefficient C_D(Re) of Wen–Yu (Schiller–Naumann below Re = 1000) [-];
/// infinite at Re = 0 (use wen_yu_cd_times_slip in kernels).
inline double wen_yu_drag_coefficient(double re) {
  return re < kWenYuNewtonReynolds ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) / re : 0.44;
}

/// C_D |slip| [m/s] with 1/Re cancelled: 24 μ/(ρ d ε) (1 + 0.15 Re^0.687) for Re < 1000, else
/// 0.44 |slip|. Finite at slip = 0.
inline double wen_yu_cd_times_slip(double eps, double slip, double d, double rho, double mu) {
  const double s = std::abs(slip);
  const double re = particle_reynolds(eps, s, d, rho, mu);
  if (re < kWenYuNewtonReynolds) {
    return 24.0 * mu / (rho * d * eps) * (1.0 + 0.15 * std::pow(re, 0.687));
  }
  return 0.44 * s;
}

/// β_Ergun = 150 (1−ε)² μ/(ε² d²) + 1.75 ρ (1−ε) |slip|/(ε d) [kg/(m³ s)].
inline double ergun_beta(double eps, double slip, double d, double rho, double mu) {
  const double solid = 1.0 - eps;
  return 150.0 * solid * solid * mu / (eps * eps * d * d) +
         1.75 * rho * solid * std::abs(slip) / (eps * d);
}

/// β_Ergun/(1−ε) = 150 (1−ε) μ/(ε² d²) + 1.75 ρ |slip|/(ε d) [kg/(m³ s)], (1−ε) cancelled.
inline double ergun_beta_per_solid_fraction(double eps, double slip, double d, double rho,
                                            double mu) {
  return 150.0 * (1.0 - eps) * mu / (eps * eps * d * d) + 1.75 * rho * std::abs(slip) / (eps * d);
}

/// β_WenYu = (3/4) C_D ρ (1−ε) |slip| ε^(−2.65)/d [kg/(m³ s)].
inline double wen_yu_beta(double eps, double slip, double d, double rho, double mu) {
  return 0.75 * wen_yu_cd_times_slip(eps, slip, d, rho, mu) * rho * (1.0 - eps) *
         std::pow(eps, -2.65) / d;
}

/// β_WenYu/(1−ε) = (3/4) C_D ρ |slip| ε^(−2.65)/d [kg/(m³ s)], (1−ε) cancelled: finite at ε = 1.
inline double wen_yu_beta_per_solid_fraction(double eps, double slip, double d, double rho,
                                             double mu) {
  return 0.75 * wen_yu_cd_times_slip(eps, slip, d, rho, mu) * rho * std::pow(eps, -2.65) / d;
}

/// Plain Gidaspow β [kg/(m³ s)]: Ergun below ε = 0.8, Wen–Yu from 0.8 on.
inline double gidaspow_beta(double eps, double slip, double d, double rho, double mu) {
  return eps < kGidaspowSwitchVoidage ? ergun_beta(eps, slip, d, rho, mu)
                                      : wen_yu_beta(eps, slip, d, rho, mu);
}

/// Plain Gidaspow β/(1−ε) [kg/(m³ s)], (1−ε) cancelled in both branches.
inline double gidaspow_beta_per_solid_fraction(double eps, double slip, double d, double rho,
                                               double mu) {
  return eps < kGidaspowSwitchVoidage ? ergun_beta_per_solid_fraction(eps, slip, d, rho, mu)
                                      : wen_yu_beta_per_solid_fraction(eps, slip, d, rho, mu);
}

/// Huilin–Gidaspow switch φ = arctan(262.5 (ε − 0.8))/π + ½ ∈ (0, 1) [-].
inline double huilin_gidaspow_blend(double eps) {
  return std::atan(262.5 * (eps - kGidaspowSwitchVoidage)) / kPi + 0.5;
}

/// Huilin–Gidaspow β = (1−φ) β_Ergun + φ β_WenYu [kg/(m³ s)].
inline double huilin_gidaspow_beta(double eps, double slip, double d, double rho, double mu) {
  const double phi = huilin_gidaspow_blend(eps);
  return (1.0 - phi) * ergun_beta(eps, slip, d, rho, mu) + phi * wen_yu_beta(eps, slip, d, rho, mu);
}

/// Huilin–Gidaspow β/(1−ε) [kg/(m³ s)], (1−ε) cancelled in both branches.
inline double huilin_gidaspow_beta_per_solid_fraction(double eps, double slip, double d, double rho,
                                                      double mu) {
  const double phi = huilin_gidaspow_blend(eps);
  return (1.0 - phi) * ergun_beta_per_solid_fraction(eps, slip, d, rho, mu) +
         phi * wen_yu_beta_per_solid_fraction(eps, slip, d, rho, mu);
}

/// Drag force on one sphere f = γ V_p (U − V) [N], γ = β/(1−ε) [kg/(m³ s)], V_p [m³],
/// slip_velocity = U − V [m/s].
inline Vec3 drag_force(double beta_per_solid_fraction, double vp, const Vec3& slip_velocity) {
  return (beta_per_solid_fraction * vp) * slip_velocity;
}

}  // namespace hotbed::coupling
