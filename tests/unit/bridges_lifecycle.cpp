// The per-pair bridge state machine (PHYSICS.md §5, §9 item 11): contact time and δmax,
// keep/break on either side of f_coh = kn δmax, reset after a break, the continuous judgement,
// and the contact times PHYSICS.md quotes for an approach speed of 0.01 m/s.
#include <gtest/gtest.h>

#include <cmath>

#include "hotbed/bridges/bridge_lifecycle.h"
#include "hotbed/core/constants.h"
#include "hotbed/params/case_params.h"

namespace {

using hotbed::kPi;
using hotbed::kZeroCelsius;
using hotbed::bridges::BridgeMaterial;
using hotbed::bridges::BridgeOutcome;
using hotbed::bridges::BridgeState;
using hotbed::bridges::Judgement;
namespace bridges = hotbed::bridges;

BridgeMaterial default_pe() {
  return bridges::make_bridge_material(hotbed::params::MaterialParams{});
}

constexpr double kDemStep = 5e-7;  // [s]
constexpr double kKn = 800.0;      // [N/m], the paper's kn
constexpr double kR = 2.5e-4;      // [m], reduced radius of two 1 mm spheres
constexpr double kCap = 1.5e-4;    // [m], 0.3 · 0.5 mm

// Largest overlap of a head-on collision of the linear spring-dashpot (PHYSICS.md §2) at
// approach speed v: δ(t) = (v/ω_d) e^(−ζ ω0 t) sin(ω_d t) peaks at ω_d t = arccos ζ, so
// δmax = (v/ω0) exp(−ζ arccos ζ / √(1 − ζ²)), ω0 = √(kn/m*), ζ = |ln e|/√(π² + ln² e).
double peak_overlap(double v, double m_eff, double kn, double e) {
  const double zeta = std::abs(std::log(e)) / std::sqrt(kPi * kPi + std::log(e) * std::log(e));
  return v * std::sqrt(m_eff / kn) * std::exp(-zeta * std::acos(zeta) / std::sqrt(1 - zeta * zeta));
}

TEST(BridgeLifecycle, ContactTimeAccumulatesAndDeltaMaxTracksTheLargestOverlap) {
  const BridgeMaterial m = default_pe();
  BridgeState s;
  const int steps = 109;  // one 1–1 mm collision ≈ 5.45e-5 s
  double largest = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double delta = 1.6e-7 * std::sin(kPi * (k + 0.5) / steps);
    largest = std::max(largest, delta);
    bridges::bridge_in_contact(s, delta, kDemStep, 383.15, kR, m, kCap);
  }
  EXPECT_NEAR(s.contact_time, steps * kDemStep, 1e-18);
  EXPECT_EQ(s.delta_max, largest);
  EXPECT_GT(s.neck_squared, 0.0);
  // A binary collision never sticks (PHYSICS.md §5): f_coh ≪ kn δmax.
  const Judgement j = bridges::bridge_at_separation(s, kKn, m);
  EXPECT_EQ(j.outcome, BridgeOutcome::kBroken);
  EXPECT_LT(j.f_coh, 1e-3 * j.f_rep_max);
  EXPECT_NEAR(j.contact_time, steps * kDemStep, 1e-18);
}

// Holds the pair at overlap delta and temperature t_hot for `factor` times the time to sinter
// (in 10⁴ equal steps: the round-off of the sum, ≈ 1e-12, stays far below the 1e-9 margins).
BridgeState hold_for(double factor, double delta, double t_hot, const BridgeMaterial& m) {
  const double t_sinter = bridges::contact_time_to_sinter(kKn, delta, t_hot, kR, m);
  const int steps = 10000;
  const double dt = factor * t_sinter / steps;
  BridgeState s;
  for (int k = 0; k < steps; ++k) bridges::bridge_in_contact(s, delta, dt, t_hot, kR, m, kCap);
  return s;
}

TEST(BridgeLifecycle, KeepOrBreakOnEitherSideOfTheThreshold) {
  const BridgeMaterial m = default_pe();
  const double delta = 1.65e-7, t_hot = 120.0 + kZeroCelsius;
  const double t_sinter = bridges::contact_time_to_sinter(kKn, delta, t_hot, kR, m);

  BridgeState above = hold_for(1.0 + 1e-9, delta, t_hot, m);
  const BridgeState before = above;
  const Judgement keep = bridges::bridge_at_separation(above, kKn, m);
  EXPECT_EQ(keep.outcome, BridgeOutcome::kSinter);
  EXPECT_NEAR(keep.f_coh / keep.f_rep_max, 1.0 + 1e-9, 1e-11);
  EXPECT_DOUBLE_EQ(keep.f_rep_max, kKn * delta);
  EXPECT_NEAR(keep.contact_time / t_sinter, 1.0 + 1e-9, 1e-11);
  // A sintered pair keeps its state (its bodies merge) and records the judged f_rep,max.
  EXPECT_EQ(above.neck_squared, before.neck_squared);
  EXPECT_EQ(above.contact_time, before.contact_time);
  EXPECT_EQ(above.delta_max, before.delta_max);
  EXPECT_EQ(above.f_rep_max, keep.f_rep_max);

  BridgeState below = hold_for(1.0 - 1e-9, delta, t_hot, m);
  const Judgement brk = bridges::bridge_at_separation(below, kKn, m);
  EXPECT_EQ(brk.outcome, BridgeOutcome::kBroken);
  EXPECT_NEAR(brk.f_coh / brk.f_rep_max, 1.0 - 1e-9, 1e-11);
  EXPECT_NEAR(brk.contact_time / t_sinter, 1.0 - 1e-9, 1e-11);

  // Exactly at the threshold the bridge breaks (f_coh > f_rep,max is strict).
  BridgeState equal;
  equal.delta_max = delta;
  equal.neck_squared = kKn * delta / (kPi * m.tensile_strength);
  ASSERT_EQ(bridges::bridge_cohesion(equal, m), kKn * delta);
  EXPECT_EQ(bridges::bridge_at_separation(equal, kKn, m).outcome, BridgeOutcome::kBroken);
}

TEST(BridgeLifecycle, ABrokenBridgeResetsAndTheNextContactStartsFromZero) {
  const BridgeMaterial m = default_pe();
  BridgeState s = hold_for(0.5, 1.65e-7, 383.15, m);
  s.f_rep_max = 1.0;  // as if judged before (continuous mode)
  ASSERT_GT(s.neck_squared, 0.0);
  EXPECT_EQ(bridges::bridge_at_separation(s, kKn, m).outcome, BridgeOutcome::kBroken);
  EXPECT_EQ(s.neck_squared, 0.0);
  EXPECT_EQ(s.delta_max, 0.0);
  EXPECT_EQ(s.contact_time, 0.0);
  EXPECT_EQ(s.f_rep_max, 0.0);
  bridges::bridge_in_contact(s, 1e-8, kDemStep, 383.15, kR, m, kCap);
  EXPECT_EQ(s.contact_time, kDemStep);
  EXPECT_EQ(s.delta_max, 1e-8);
  EXPECT_EQ(s.neck_squared, bridges::grow_neck(0.0, 383.15, kDemStep, kR, m, kCap));
}

TEST(BridgeLifecycle, AtOrBelowSofteningNothingGrowsOrSinters) {
  const BridgeMaterial m = default_pe();
  EXPECT_TRUE(
      std::isinf(bridges::contact_time_to_sinter(kKn, 1e-7, m.softening_temperature, kR, m)));
  BridgeState s;
  for (int k = 0; k < 1000; ++k) {
    bridges::bridge_in_contact(s, 1e-9, 1e-2, m.softening_temperature, kR, m, kCap);  // 10 s
  }
  EXPECT_EQ(s.neck_squared, 0.0);
  EXPECT_NEAR(s.contact_time, 10.0, 1e-12);
  const Judgement j = bridges::bridge_at_separation(s, kKn, m);
  EXPECT_EQ(j.outcome, BridgeOutcome::kBroken);
  EXPECT_EQ(j.f_coh, 0.0);
}

TEST(BridgeLifecycle, ContinuousJudgementSintersOnlyWhileUnloading) {
  const BridgeMaterial m = default_pe();
  const double t_cold = m.softening_temperature;  // no growth: the neck is set by hand
  const double f_coh = 2e-4;                      // [N]
  BridgeState s;
  s.neck_squared = f_coh / (kPi * m.tensile_strength);
  // Loading up to δ = 2e-7 m (kn δ ≤ 1.6e-4 N < f_coh): never unloading, so no sinter.
  for (int k = 1; k <= 20; ++k) {
    const double delta = k * 1e-8;
    bridges::bridge_in_contact(s, delta, kDemStep, t_cold, kR, m, kCap);
    const Judgement j = bridges::bridge_continuous_check(s, delta, kKn, m);
    EXPECT_EQ(j.outcome, BridgeOutcome::kNone) << "loading, δ = " << delta;
    EXPECT_DOUBLE_EQ(j.f_rep_max, kKn * delta);
    EXPECT_DOUBLE_EQ(s.f_rep_max, kKn * delta);
  }
  // Held at δ = δmax: not unloading either.
  bridges::bridge_in_contact(s, 2e-7, kDemStep, t_cold, kR, m, kCap);
  EXPECT_EQ(bridges::bridge_continuous_check(s, 2e-7, kKn, m).outcome, BridgeOutcome::kNone);
  // The first unloading step sinters.
  bridges::bridge_in_contact(s, 1.9e-7, kDemStep, t_cold, kR, m, kCap);
  const Judgement j = bridges::bridge_continuous_check(s, 1.9e-7, kKn, m);
  EXPECT_EQ(j.outcome, BridgeOutcome::kSinter);
  EXPECT_DOUBLE_EQ(j.f_coh, f_coh);
  EXPECT_DOUBLE_EQ(j.f_rep_max, kKn * 2e-7);
  EXPECT_NEAR(j.contact_time, 22 * kDemStep, 1e-18);

  // Unloading with f_coh ≤ kn δmax: no sinter, nothing reset.
  BridgeState weak;
  weak.neck_squared = 1e-4 / (kPi * m.tensile_strength);  // f_coh = 1e-4 N < kn · 2e-7
  bridges::bridge_in_contact(weak, 2e-7, kDemStep, t_cold, kR, m, kCap);
  bridges::bridge_in_contact(weak, 1e-7, kDemStep, t_cold, kR, m, kCap);
  EXPECT_EQ(bridges::bridge_continuous_check(weak, 1e-7, kKn, m).outcome, BridgeOutcome::kNone);
  EXPECT_EQ(weak.delta_max, 2e-7);
  EXPECT_EQ(weak.contact_time, 2 * kDemStep);
}

TEST(BridgeLifecycle, ContactTimeToSinterIsTheClosedForm) {
  const BridgeMaterial m = default_pe();
  const double t_hot = 383.15, delta = 1.65e-7;
  const double mu = bridges::particle_viscosity(t_hot, m.viscosity_prefactor, m.activation_energy);
  const double closed =
      2.0 * mu * kKn * delta / (3.0 * m.surface_tension * kR * kPi * m.tensile_strength);
  EXPECT_NEAR(bridges::contact_time_to_sinter(kKn, delta, t_hot, kR, m) / closed, 1.0, 1e-14);
}

TEST(BridgeLifecycle, PeakOverlapOfTheDampedCollision) {
  // The closed form against a direct integration of m* δ'' = −kn δ − η_n δ' (semi-implicit
  // Euler, Δt = 1e-10 s ≈ tc/5e5: the peak is resolved to ≈ 1e-5 relative, tolerance 1e-4).
  const double m1 = 920.0 * 4.0 / 3.0 * kPi * std::pow(0.5e-3, 3);  // 4.817e-7 kg
  const double m_eff = 0.5 * m1, v0 = 0.01, e = 0.9;
  const double log_e = std::log(e);
  const double eta =
      2.0 * std::sqrt(m_eff * kKn) * std::abs(log_e) / std::sqrt(kPi * kPi + log_e * log_e);
  double delta = 0.0, v = v0, peak = 0.0;
  const double dt = 1e-10;
  while (v > 0.0) {
    v += dt * (-kKn * delta - eta * v) / m_eff;
    delta += dt * v;
    peak = std::max(peak, delta);
  }
  EXPECT_NEAR(peak / peak_overlap(v0, m_eff, kKn, e), 1.0, 1e-4);
}

TEST(BridgeLifecycle, ContactTimesOfPhysicsMd) {
  // PHYSICS.md §5: the contact time after which f_coh = kn δmax for two 1 mm PE spheres that
  // met at 0.01 m/s, with δmax the damped (e = 0.9) peak overlap 1.648e-7 m (the undamped
  // v √(m*/kn) = 1.735e-7 m gives 0.709 s at 100 °C, outside the printed 0.67). PHYSICS.md
  // prints two significant figures, so the tolerance is half a unit of the last printed digit;
  // the computed times are 0.673, 0.172, 0.0469, 0.0137 s.
  const BridgeMaterial m = default_pe();
  const double m1 = 920.0 * 4.0 / 3.0 * kPi * std::pow(0.5e-3, 3);
  const double m_eff = 0.5 * m1;
  const double delta_max = peak_overlap(0.01, m_eff, kKn, 0.9);
  EXPECT_NEAR(delta_max, 1.648e-7, 0.0005e-7);
  const double celsius[] = {100.0, 110.0, 120.0, 130.0};
  const double printed[] = {0.67, 0.17, 0.047, 0.014};
  const double half_unit[] = {0.005, 0.005, 0.0005, 0.0005};
  for (int k = 0; k < 4; ++k) {
    const double t =
        bridges::contact_time_to_sinter(kKn, delta_max, celsius[k] + kZeroCelsius, kR, m);
    EXPECT_NEAR(t, printed[k], half_unit[k]) << celsius[k] << " °C: " << t << " s";
  }
  const double undamped = 0.01 * std::sqrt(m_eff / kKn);
  EXPECT_GT(std::abs(bridges::contact_time_to_sinter(kKn, undamped, 373.15, kR, m) - 0.67), 0.005);
}

}  // namespace
