// A bridge's state at a fixed physical time does not depend on the DEM step (docs/model.md,
// "Contact times in physical time"). Two 0.8 mm PE spheres at 110 °C meet head on, alone (no
// gravity, no walls), stepped by the real DemStepper at Δt = 5e-7, 1e-6, 2e-6 and 4e-6 s, the
// contact starting at four phases inside the step.
//
// Closed forms (PHYSICS.md §2, §5): linear spring-dashpot with kn = 800 N/m, e = 0.9, m* = m/2:
// t_c = π/(ω0 √(1 − ζ²)); the neck grows at dx²/dt = 3 γ r/(2 μ_p(T)) with r the reduced radius.
//
// Tolerances and why:
//  - Contact time at the judgement, and so the neck (x² = rate · t_con): 1.5 % of t_c. Counted by
//  whole
//    steps they are off by up to Δt/2 (±5 % at 4e-6 s, with the phase); placed inside the step
//    they keep only the integrator's own error on the collision, ω0 Δt = 0.32 at 4e-6 s, which
//    changes the duration by about 1 %.
//  - Largest overlap: 2.5 % of the closed-form peak. The sampled and interpolated peak keep the
//    velocity-Verlet error of a contact that starts inside a step (the rebound speed itself
//    spreads by ±2 % with the phase at 4e-6 s, the same in every DEM code with this law).
//  - Capture: a pair slow enough is held by its growing bridge and never separates. The
//    threshold speed v* (bisection at 110 °C) is 4.79–4.83e-6 m/s over the four steps with
//    contact times in physical time, and was 4.85–5.09e-6 m/s by whole steps; speeds 3 % either
//    side of 4.8e-6 m/s must give the same outcome at every step.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "hotbed/bridges/viscous_flow_bridge.h"
#include "two_body_setup.h"

using namespace hotbed;

namespace {

constexpr double kRadius = 0.4e-3;  // m
constexpr double kDensity = 920.0;  // kg/m³
constexpr double kHot = 383.15;     // K, 110 °C
const double kSteps[] = {5e-7, 1e-6, 2e-6, 4e-6};

params::CaseParams two_sphere_case(double dt) {
  params::CaseParams p = test_support::without_walls_or_gravity(test_support::dem_only_case());
  p.bridges.enabled = true;
  p.geometry.width = p.geometry.height = p.geometry.thickness = 0.01;
  p.numerics.dem_time_step = dt;
  return p;
}

struct Collision {
  double contact_time = 0.0;  // [s] of the contact that ended
  double delta_max = 0.0;     // [m] just before it ended
  double neck_squared = 0.0;  // [m²] at the judgement (the pair kept in contact: now)
  bool touching = false;      // still in contact at the end
  bool sintered = false;
};

// Head on at closing speed v [m/s]; the contact begins after `lead` [s], run for `duration` [s].
Collision collide(double dt, double v, double lead, double duration) {
  const params::CaseParams p = two_sphere_case(dt);
  sim::SimulationState s = test_support::make_state(p);
  const double gap = v * lead;
  const Vec3 centre(0.005, 0.005, 0.005);
  s.particles.add(centre - Vec3(kRadius + gap / 2, 0, 0), Vec3(v / 2, 0, 0), Vec3::Zero(), kRadius,
                  kDensity, kHot, 0);
  s.particles.add(centre + Vec3(kRadius + gap / 2, 0, 0), Vec3(-v / 2, 0, 0), Vec3::Zero(), kRadius,
                  kDensity, kHot, 0);
  sim::DemStepper stepper(p, 1);
  stepper.prepare(s);
  Collision c;
  const long steps = std::lround(duration / dt);
  for (long n = 0; n < steps; ++n) {
    EXPECT_TRUE(stepper.step(s, nullptr, true).ok());
    if (s.pairs.size() > 0 && s.pairs.touching[0]) {
      c.delta_max = s.pairs.delta_max[0];
      c.neck_squared = s.pairs.neck_squared[0];
    }
  }
  c.touching = s.pairs.size() > 0 && s.pairs.touching[0];
  if (!s.ended_contact_times.empty()) c.contact_time = s.ended_contact_times.back();
  c.sintered = s.sintered_pairs > 0;
  return c;
}

double neck_growth_rate() {
  const params::CaseParams p = two_sphere_case(1e-6);
  const auto m = bridges::make_bridge_material(p.materials[0]);
  return bridges::neck_growth_rate(kHot, kRadius / 2, m);
}

struct Oscillator {
  double omega0, zeta;
};

Oscillator contact_oscillator() {
  const params::CaseParams p = two_sphere_case(1e-6);
  const double mass = kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  const double e = p.contact.restitution;
  const double zeta =
      -std::log(e) / std::sqrt(std::numbers::pi * std::numbers::pi + std::log(e) * std::log(e));
  return {std::sqrt(p.contact.normal_stiffness / (mass / 2)), zeta};
}

}  // namespace

TEST(BridgeTimeStep, ContactTimeAndNeckOfACollisionAreTheSameAtEveryStep) {
  const Oscillator o = contact_oscillator();
  const double omega_d = o.omega0 * std::sqrt(1 - o.zeta * o.zeta);
  const double t_c = std::numbers::pi / omega_d;
  const double rate = neck_growth_rate();
  const double v = 0.01;  // m/s: a gentle collision of the bed
  // Peak of the damped oscillator δ = (v/ω_d) e^{−ζ ω0 t} sin(ω_d t), at tan(ω_d t) = ω_d/(ζ ω0).
  const double t_peak = std::atan2(omega_d, o.zeta * o.omega0) / omega_d;
  const double peak =
      v / omega_d * std::exp(-o.zeta * o.omega0 * t_peak) * std::sin(omega_d * t_peak);
  for (double dt : kSteps) {
    for (double phase : {0.0, 0.25, 0.5, 0.75}) {
      SCOPED_TRACE(testing::Message() << "dt " << dt << " phase " << phase);
      const Collision c = collide(dt, v, 4e-5 + phase * dt, 2e-4);
      EXPECT_FALSE(c.touching);
      EXPECT_FALSE(c.sintered) << "a binary collision never sticks (PHYSICS.md §5)";
      EXPECT_NEAR(c.contact_time, t_c, 0.015 * t_c);
      EXPECT_NEAR(c.delta_max, peak, 0.025 * peak);
      // The neck counts the same intervals as the contact time: at the last step in contact it
      // is rate · t_con less the last share.
      EXPECT_LE(c.neck_squared, rate * c.contact_time * (1 + 1e-12));
      EXPECT_GE(c.neck_squared, rate * (c.contact_time - dt) * (1 - 1e-12));
    }
  }
}

TEST(BridgeTimeStep, APairJustSlowEnoughIsHeldByItsBridgeAtEveryStep) {
  const double threshold = 4.8e-6;  // m/s, the capture speed at 110 °C (header comment)
  const double rate = neck_growth_rate();
  const double duration = 2e-3;  // s
  for (double dt : kSteps) {
    SCOPED_TRACE(testing::Message() << "dt " << dt);
    const Collision slow = collide(dt, 0.97 * threshold, 1.03e-4, duration);
    EXPECT_TRUE(slow.touching) << "held by the bridge";
    EXPECT_FALSE(slow.sintered);
    // In contact since ≈ 1.03e-4 s: the neck grew for the rest of the run.
    const double in_contact = duration - 1.03e-4;
    EXPECT_NEAR(slow.neck_squared, rate * in_contact, 0.01 * rate * in_contact);
    const Collision fast = collide(dt, 1.03 * threshold, 1.03e-4, duration);
    EXPECT_FALSE(fast.touching) << "separated: the bridge broke";
    EXPECT_FALSE(fast.sintered);
  }
}

TEST(BridgeTimeStep, ABridgeKeepsItsStateAcrossNeighbourRebuilds) {
  // The same bridge-held pair at rest and carried along at 1 m/s: the carried one's list is
  // rebuilt many times during the contact, and the contact laws see only relative motion, so
  // its neck, δmax and contact time must be the resting pair's.
  const double v = 0.97 * 4.8e-6, lead = 1.03e-4, duration = 2e-3, dt = 2e-6;
  const auto held_pair = [&](double carry, int& builds) {
    const params::CaseParams p = two_sphere_case(dt);
    sim::SimulationState s = test_support::make_state(p);
    const double gap = v * lead;
    const Vec3 centre(0.002, 0.005, 0.005), drift(carry, 0, 0);
    s.particles.add(centre - Vec3(kRadius + gap / 2, 0, 0), drift + Vec3(v / 2, 0, 0), Vec3::Zero(),
                    kRadius, kDensity, kHot, 0);
    s.particles.add(centre + Vec3(kRadius + gap / 2, 0, 0), drift - Vec3(v / 2, 0, 0), Vec3::Zero(),
                    kRadius, kDensity, kHot, 0);
    sim::DemStepper stepper(p, 1);
    stepper.prepare(s);
    const int before = s.neighbors.builds();
    for (long n = 0; n < std::lround(duration / dt); ++n)
      EXPECT_TRUE(stepper.step(s, nullptr, true).ok());
    builds = s.neighbors.builds() - before;
    EXPECT_TRUE(s.pairs.size() > 0 && s.pairs.touching[0]);
    return std::vector<double>{s.pairs.neck_squared[0], s.pairs.delta_max[0],
                               s.pairs.contact_time[0]};
  };
  int rebuilds_at_rest = 0, rebuilds_carried = 0;
  const std::vector<double> rest = held_pair(0.0, rebuilds_at_rest);
  const std::vector<double> carried = held_pair(1.0, rebuilds_carried);
  EXPECT_EQ(rebuilds_at_rest, 0);
  EXPECT_GT(rebuilds_carried, 5);
  for (std::size_t q = 0; q < rest.size(); ++q)
    EXPECT_NEAR(carried[q], rest[q], 1e-6 * std::abs(rest[q])) << "field " << q;
}
