// Viscous-flow bridge kernels against closed forms (PHYSICS.md §5, §9 item 11): the particle
// viscosity of the default PE, Eq. 3 at constant T, the integral of its rate over a heating
// ramp, the softening threshold, the neck cap and the cohesion constant.
#include <gtest/gtest.h>

#include <cmath>

#include "hotbed/bridges/viscous_flow_bridge.h"
#include "hotbed/core/constants.h"
#include "hotbed/params/case_params.h"

namespace {

using hotbed::kPi;
using hotbed::kZeroCelsius;
using hotbed::bridges::BridgeMaterial;
using hotbed::params::BridgeRadius;
namespace bridges = hotbed::bridges;

BridgeMaterial default_pe() {
  return bridges::make_bridge_material(hotbed::params::MaterialParams{});
}

constexpr double kDemStep = 5e-7;      // [s], the paper's DEM step
constexpr double kRadius1mm = 0.5e-3;  // [m]

// Composite Simpson rule of f on [a, b] with n (even) intervals.
template <typename F>
double simpson(F f, double a, double b, int n) {
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int k = 1; k < n; ++k) sum += (k % 2 == 1 ? 4.0 : 2.0) * f(a + k * h);
  return sum * h / 3.0;
}

TEST(ViscousFlowBridge, MaterialFromCaseParams) {
  const BridgeMaterial m = default_pe();
  EXPECT_DOUBLE_EQ(m.tensile_strength, 30e6);
  EXPECT_DOUBLE_EQ(m.surface_tension, 0.0275);
  EXPECT_DOUBLE_EQ(m.softening_temperature, 368.15);
  EXPECT_DOUBLE_EQ(m.viscosity_prefactor, 9.18e-17);
  EXPECT_DOUBLE_EQ(m.activation_energy, 162.4e3);
  EXPECT_DOUBLE_EQ(hotbed::kGasConstant, 8.314462618);
}

TEST(ViscousFlowBridge, ParticleViscosityOfTheDefaultPolyethylene) {
  // PHYSICS.md §5 prints μ_p to two or three digits from a reconstructed μ0, Es; 3 % covers
  // that rounding (the largest deviation is 1.8 %, at 120 °C).
  const BridgeMaterial m = default_pe();
  const double celsius[] = {100.0, 110.0, 120.0, 130.0};
  const double printed[] = {4.9e6, 1.25e6, 3.4e5, 1.0e5};
  for (int k = 0; k < 4; ++k) {
    const double mu = bridges::particle_viscosity(celsius[k] + kZeroCelsius, m.viscosity_prefactor,
                                                  m.activation_energy);
    EXPECT_NEAR(mu / printed[k], 1.0, 0.03) << celsius[k] << " °C: " << mu << " Pa s";
  }
}

TEST(ViscousFlowBridge, GrowthRateIsThreeGammaROverTwoMu) {
  const BridgeMaterial m = default_pe();
  const double t = 383.15, r = 2.5e-4;
  const double mu = bridges::particle_viscosity(t, m.viscosity_prefactor, m.activation_energy);
  EXPECT_NEAR(bridges::neck_growth_rate(t, r, m) * 2.0 * mu / (3.0 * m.surface_tension * r), 1.0,
              1e-14);
}

TEST(ViscousFlowBridge, BridgeRadiusForms) {
  // Reduced radius (the paper's): a/2 for equal spheres; 2.5e-4 m for two 1 mm spheres.
  EXPECT_DOUBLE_EQ(bridges::bridge_radius(kRadius1mm, kRadius1mm, BridgeRadius::kReduced), 2.5e-4);
  // Frenkel's form: the particle radius a for equal spheres, the harmonic mean otherwise.
  EXPECT_DOUBLE_EQ(bridges::bridge_radius(kRadius1mm, kRadius1mm, BridgeRadius::kParticle),
                   kRadius1mm);
  EXPECT_DOUBLE_EQ(bridges::bridge_radius(0.5e-3, 0.4e-3, BridgeRadius::kReduced), 0.2e-3 / 0.9);
  EXPECT_DOUBLE_EQ(bridges::bridge_radius(0.5e-3, 0.4e-3, BridgeRadius::kParticle), 0.4e-3 / 0.9);
  EXPECT_DOUBLE_EQ(bridges::bridge_radius(0.4e-3, 0.5e-3, BridgeRadius::kParticle),
                   bridges::bridge_radius(0.5e-3, 0.4e-3, BridgeRadius::kParticle));
  // The cap uses the smaller sphere: 0.3 · 0.4 mm.
  EXPECT_DOUBLE_EQ(bridges::neck_cap_radius(0.5e-3, 0.4e-3, 0.3), 0.3 * 0.4e-3);
}

TEST(ViscousFlowBridge, NeckGrowthAtConstantTemperatureIsEquation3) {
  // N equal increments: the sum is exact to ≈ N ε (2e5 · 1.1e-16 ≈ 2e-11); 1e-10 is round-off.
  const BridgeMaterial m = default_pe();
  const double r = 2.5e-4, cap = bridges::neck_cap_radius(kRadius1mm, kRadius1mm, 0.3);
  for (const double celsius : {100.0, 110.0, 120.0, 130.0}) {
    const double t_hot = celsius + kZeroCelsius;
    const int steps = 200000;  // 0.1 s
    double x2 = 0.0;
    for (int k = 0; k < steps; ++k) x2 = bridges::grow_neck(x2, t_hot, kDemStep, r, m, cap);
    const double mu =
        bridges::particle_viscosity(t_hot, m.viscosity_prefactor, m.activation_energy);
    const double eq3 = 3.0 * m.surface_tension * r * (steps * kDemStep) / (2.0 * mu);
    EXPECT_NEAR(x2 / eq3, 1.0, 1e-10) << celsius << " °C";
    EXPECT_LT(x2, cap * cap) << "the cap must not bite in this test";
  }
}

TEST(ViscousFlowBridge, HeatingRampIntegratesTheRateToOnePpm) {
  // The DEM loop passes the temperature at the start of each step: a left Riemann sum of the
  // rate, first order in Δt. For a realistic ramp (5 K/s, 105 → 115 °C over 2 s, 4e6 steps)
  // its error ≈ Δt/2 (f(b) − f(a)) / ∫f ≈ 1.7e-7, inside 1e-6; the quadrature (Simpson, 2e5
  // intervals) is exact to ≈ 1e-14.
  const BridgeMaterial m = default_pe();
  const double r = 2.5e-4, cap = 1.0;  // no cap
  const double t0 = 378.15, rate_k = 5.0, duration = 2.0;
  const auto temperature = [&](double t) { return t0 + rate_k * t; };
  const auto f = [&](double t) { return bridges::neck_growth_rate(temperature(t), r, m); };
  const int steps = static_cast<int>(std::lround(duration / kDemStep));
  double x2 = 0.0;
  for (int k = 0; k < steps; ++k) {
    x2 = bridges::grow_neck(x2, temperature(k * kDemStep), kDemStep, r, m, cap);
  }
  const double exact = simpson(f, 0.0, duration, 200000);
  const double rel = x2 / exact - 1.0;
  EXPECT_LT(std::abs(rel), 1e-6) << rel;
  // …and the error is that of the step's sampling of T alone (to 2 %: higher-order terms).
  const double euler = -0.5 * kDemStep * (f(duration) - f(0.0)) / exact;
  EXPECT_NEAR(rel / euler, 1.0, 0.02) << rel << " vs " << euler;
}

TEST(ViscousFlowBridge, StepIsExactAtTheTemperatureItIsGiven) {
  // A fast ramp (300 K/s, 100 → 130 °C in 0.1 s: μ_p falls by a factor ≈ 49) sampled at the
  // midpoint of each step: second order, so the kernel integrates ∫ 3γr/(2μ(T(t))) dt to
  // ≈ 1e-12; 1e-9 leaves room for the round-off of 2e5 additions.
  const BridgeMaterial m = default_pe();
  const double r = 2.5e-4, cap = 1.0;
  const double t0 = 373.15, rate_k = 300.0, duration = 0.1;
  const auto temperature = [&](double t) { return t0 + rate_k * t; };
  const auto f = [&](double t) { return bridges::neck_growth_rate(temperature(t), r, m); };
  const int steps = static_cast<int>(std::lround(duration / kDemStep));
  double x2 = 0.0;
  for (int k = 0; k < steps; ++k) {
    x2 = bridges::grow_neck(x2, temperature((k + 0.5) * kDemStep), kDemStep, r, m, cap);
  }
  const double exact = simpson(f, 0.0, duration, 200000);
  EXPECT_NEAR(x2 / exact, 1.0, 1e-9);
}

TEST(ViscousFlowBridge, NoGrowthAtOrBelowSoftening) {
  const BridgeMaterial m = default_pe();
  const double r = 2.5e-4, cap = 1.5e-4, x2 = 1e-12;
  EXPECT_EQ(bridges::grow_neck(x2, m.softening_temperature, 1.0, r, m, cap), x2);
  EXPECT_EQ(bridges::grow_neck(x2, m.softening_temperature - 10.0, 1.0, r, m, cap), x2);
  EXPECT_EQ(bridges::grow_neck(0.0, 300.0, 1.0, r, m, cap), 0.0);
  EXPECT_EQ(bridges::neck_growth_rate(m.softening_temperature, r, m), 0.0);
  EXPECT_GT(bridges::grow_neck(x2, m.softening_temperature + 1e-6, 1.0, r, m, cap), x2);
}

TEST(ViscousFlowBridge, NeckIsCapped) {
  const BridgeMaterial m = default_pe();
  const double r = 2.5e-4, cap = bridges::neck_cap_radius(kRadius1mm, kRadius1mm, 0.3);
  // At 130 °C the neck would reach x = 0.3 r_min = 1.5e-4 m after ≈ 220 s; one 1e5 s step.
  const double x2 = bridges::grow_neck(0.0, 403.15, 1e5, r, m, cap);
  EXPECT_EQ(x2, cap * cap);
  EXPECT_EQ(bridges::grow_neck(x2, 403.15, kDemStep, r, m, cap), cap * cap);
  // Just below the cap a step that does not reach it is not altered.
  const double below = 0.5 * cap * cap;
  EXPECT_LT(bridges::grow_neck(below, 403.15, kDemStep, r, m, cap), cap * cap);
}

TEST(ViscousFlowBridge, CohesionConstantOfPhysicsMd) {
  // f_coh = π x² σ with x² = 3γ r t/(2μ): f_coh = (3 γ r π σ/2) t/μ, 971.9 N·Pa for
  // r = 2.5e-4 m (PHYSICS.md prints four digits: ±0.05).
  const BridgeMaterial m = default_pe();
  const double r = bridges::bridge_radius(kRadius1mm, kRadius1mm, BridgeRadius::kReduced);
  const double constant = 1.5 * m.surface_tension * r * kPi * m.tensile_strength;
  EXPECT_NEAR(constant, 971.9, 0.05);
  const double t_hot = 383.15, time = 0.17;
  const double mu = bridges::particle_viscosity(t_hot, m.viscosity_prefactor, m.activation_energy);
  const double x2 = bridges::grow_neck(0.0, t_hot, time, r, m, 1.0);
  EXPECT_NEAR(bridges::cohesion_force(x2, m.tensile_strength) / (constant * time / mu), 1.0, 1e-14);
}

TEST(ViscousFlowBridge, RepulsionLimitAndStrictJudgement) {
  EXPECT_DOUBLE_EQ(bridges::repulsion_limit(800.0, 1.5e-7), 1.2e-4);
  EXPECT_TRUE(bridges::sinters(1.0 + 1e-12, 1.0));
  EXPECT_FALSE(bridges::sinters(1.0, 1.0)) << "equality breaks (f_coh > f_rep,max is strict)";
  EXPECT_FALSE(bridges::sinters(0.0, 0.0)) << "no bridge, no contact: nothing sinters";
  EXPECT_DOUBLE_EQ(bridges::cohesion_force(1e-12, 30e6), kPi * 3e-5);
}

}  // namespace
