// PHYSICS.md §9 item 10: a single fixed particle in hot gas heats exponentially with the
// predicted time constant.
//
// A 1 mm PE sphere (ρ_p 920 kg/m³, c_p 2010 J/(kg K)) at rest at 368.15 K in the Table 2 gas
// (ρ 0.9213, μ 1.85e-5, k 0.029, cp 1800) at 383.15 K rising past it at 0.75 m/s, ε = 1 around
// it. One sphere does not change the gas, so the gas field is held fixed. The engine's path:
// DragCoupling::freeze (U at the sphere), then HeatCoupling::freeze every CFD step (200 DEM
// sub-steps of 5e-7 s) and HeatCoupling::add_heat every sub-step, for 3 s.
//
// Prediction, written out independently of the code under test:
//   Re = ρ d |U| / μ = 37.35,  Pr = cp μ / k = 1.14828,  Nu = 2 + 0.6 Re^½ Pr^⅓ = 5.83983
//   h = Nu k / d = 169.355 W/(m² K),  τ = m c_p / (h π d²) = ρ_p d c_p / (6 h) = 1.81985 s
//   T(t) = T_g + (T0 − T_g) exp(−t/τ)
// PHYSICS.md says τ ≈ 2–3 s (with h ≈ 160); the table gas gives the 1.82 s above.
// Tolerances: the fitted τ within 1 % (the validation criterion); T(t) within 1e-6 K of the
// closed form, since the update is exact for constant h and T_g and only round-off (6e6
// additions to a 383 K value, ½ ulp = 2.8e-14 K each: ≤ 1.7e-7 K) separates them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "hotbed/core/constants.h"
#include "hotbed/coupling/drag_coupling.h"
#include "hotbed/energy/heat_coupling.h"
#include "hotbed/gas/gas_field.h"

using namespace hotbed;

TEST(ParticleHeating, SingleSphereHeatsWithThePredictedTimeConstant) {
  constexpr double kRho = 0.9213, kMu = 1.85e-5, kK = 0.029, kCpGas = 1800.0;
  constexpr double kRhoP = 920.0, kCpP = 2010.0, kD = 1e-3;
  constexpr double kT0 = 368.15, kTg = 383.15, kU = 0.75;
  constexpr double kDemDt = 5e-7, kDuration = 3.0;
  constexpr int kSubSteps = 200;  // per CFD step (1e-4 s)

  const double re = kRho * kD * kU / kMu;
  const double nu = 2.0 + 0.6 * std::sqrt(re) * std::cbrt(kCpGas * kMu / kK);
  const double h = nu * kK / kD;
  const double tau = kRhoP * kD * kCpP / (6.0 * h);
  ASSERT_NEAR(tau, 1.819845, 1e-6);

  const gas::GasGrid grid;                 // the paper grid; the sphere sits mid-bed
  gas::GasField gas(grid, 101325.0, kTg);  // ε = 1 everywhere
  std::fill(gas.w.begin(), gas.w.end(), kU);
  particles::ParticleStore p;
  p.add(Vec3(0.03, 5e-4, 0.1), Vec3::Zero(), Vec3::Zero(), 0.5 * kD, kRhoP, kT0, 0);

  coupling::DragCoupling drag(grid, kRho, kMu, params::DragModel::kGidaspow, 0.3);
  energy::HeatCoupling heat(grid, kRho, kMu, kK, kCpGas, params::NusseltModel::kRanzMarshall, 0.3,
                            {kCpP});
  ASSERT_TRUE(heat.compatible(gas, p));
  drag.freeze(gas, p);  // U = (0, 0, 0.75) at the sphere; steady gas, fixed sphere: U is final

  const auto steps = static_cast<long>(std::llround(kDuration / kDemDt));
  const long tau_step = std::lround(tau / kDemDt);
  double worst = 0.0, heat_taken = 0.0, t_at_tau = 0.0;
  for (long s = 0; s < steps; ++s) {
    if (s % kSubSteps == 0) {
      heat_taken += p.heat_sum[0];  // what the gas would lose at this CFD step
      heat.freeze(gas, p);
    }
    heat.add_heat(p, kDemDt);
    const long done = s + 1;
    if (done == tau_step) t_at_tau = p.temperature[0];
    if (done % 100000 == 0) {
      const double t = done * kDemDt;
      const double exact = kTg + (kT0 - kTg) * std::exp(-t / tau);
      worst = std::max(worst, std::abs(p.temperature[0] - exact));
    }
  }
  heat_taken += p.heat_sum[0];
  EXPECT_NEAR(p.heat_coefficient[0], h * kPi * kD * kD, 1e-12 * h * kPi * kD * kD);
  EXPECT_LT(worst, 1e-6) << "T(t) against the closed form [K]";

  const double t_fit = tau_step * kDemDt;
  const double tau_fit = -t_fit / std::log((t_at_tau - kTg) / (kT0 - kTg));
  const double error = std::abs(tau_fit - tau) / tau;
  std::printf(
      "h = %.3f W/(m^2 K), tau predicted = %.6f s, tau fitted at t = %.6f s: %.6f s "
      "(rel. error %.2e); max |T - closed form| = %.2e K; T(3 s) = %.4f K\n",
      h, tau, t_fit, tau_fit, error, worst, p.temperature[0]);
  EXPECT_LT(error, 0.01);
  EXPECT_GT(tau, 1.0);
  EXPECT_LT(tau, 3.0) << "PHYSICS.md §4: a particle time constant of a few seconds";

  // The sphere's energy balance: the heat it took is its enthalpy change.
  const double capacity = p.mass[0] * kCpP;
  EXPECT_NEAR(heat_taken, capacity * (p.temperature[0] - kT0),
              1e-9 * capacity * (p.temperature[0] - kT0));
}
