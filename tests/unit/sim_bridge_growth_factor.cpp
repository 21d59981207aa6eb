// The neck growth with the growth factor exp(−Es/(R T)) kept per sphere
// (BridgeContacts::refresh_growth_factors): each step's growth equals the one evaluated with
// its own exponential (bridges/viscous_flow_bridge.h grow_neck) to the bit, the hotter sphere
// sets it, a temperature change is followed at the next refresh, and the factors follow the
// spheres through a reordering (they are kept by id).
#include <gtest/gtest.h>

#include <vector>

#include "hotbed/bridges/viscous_flow_bridge.h"
#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/contact_law_builder.h"
#include "hotbed/contact/normal_spring_dashpot.h"
#include "hotbed/contact/pair_history.h"
#include "hotbed/params/case_params.h"
#include "hotbed/particles/particle_store.h"
#include "hotbed/sim/bridge_contacts.h"

using namespace hotbed;

namespace {

constexpr double kDt = 5e-7;

struct Pair {
  params::CaseParams p;
  particles::ParticleStore spheres;
  contact::PairHistory history;
  contact::PairCoefficients c;
};

// Two touching PE spheres of 1 and 0.8 mm above the softening point.
Pair touching_pair(double t0, double t1) {
  Pair s;
  s.p.bridges.enabled = true;
  s.spheres.add(Vec3(1e-3, 5e-4, 1e-3), Vec3::Zero(), Vec3::Zero(), 5e-4, 920, t0, 0);
  s.spheres.add(Vec3(1.899e-3, 5e-4, 1e-3), Vec3::Zero(), Vec3::Zero(), 4e-4, 920, t1, 0);
  s.history.reset(1);
  s.c = contact::make_coefficients(s.p.contact, s.p.materials).pair(0, 0);
  return s;
}

// x² after one more step of entry 0, as the lifecycle computes it with its own exponential.
double expected_neck(const Pair& s, double x2, double t_hot) {
  const bridges::BridgeMaterial m = bridges::make_bridge_material(s.p.materials[0]);
  const double r = bridges::bridge_radius(5e-4, 4e-4, s.p.bridges.radius);
  const double cap = bridges::neck_cap_radius(5e-4, 4e-4, s.p.bridges.neck_cap);
  return bridges::grow_neck(x2, t_hot, kDt, r, m, cap);
}

double step(sim::BridgeContacts& b, Pair& s, int i, int j) {
  b.refresh_growth_factors(s.spheres, 1);
  const double r_eff = contact::reduced_radius(s.spheres.radius[i], s.spheres.radius[j]);
  b.in_contact<contact::LinearSpring>(s.history, 0, s.spheres, i, j, 1e-6, kDt, s.c, r_eff);
  return s.history.neck_squared[0];
}

}  // namespace

TEST(BridgeGrowthFactor, GrowthEqualsTheExponentialOfTheHotterSphere) {
  Pair s = touching_pair(383.15, 393.15);  // sphere 1 is hotter
  sim::BridgeContacts b(s.p);
  double x2 = step(b, s, 0, 1);
  EXPECT_EQ(x2, expected_neck(s, 0.0, 393.15));
  EXPECT_GT(x2, 0.0);
  // Sphere 0 heats past sphere 1: the next step grows with its temperature.
  s.spheres.temperature[0] = 403.15;
  const double before = x2;
  x2 = step(b, s, 0, 1);
  EXPECT_EQ(x2, expected_neck(s, before, 403.15));
  // A stale factor (393.15 K) would have grown the neck less.
  EXPECT_GT(x2 - before, expected_neck(s, before, 393.15) - before);
}

TEST(BridgeGrowthFactor, FactorsFollowTheSpheresThroughAReordering) {
  Pair s = touching_pair(383.15, 393.15);
  sim::BridgeContacts b(s.p);
  double x2 = step(b, s, 0, 1);
  s.spheres.permute(std::vector<std::int32_t>{1, 0});  // now the hotter sphere is at index 0
  const double before = x2;
  x2 = step(b, s, 1, 0);
  EXPECT_EQ(x2, expected_neck(s, before, 393.15));
  // Cooled below the softening point, nothing grows any more.
  s.spheres.temperature[0] = s.spheres.temperature[1] = s.p.materials[0].softening_temperature;
  EXPECT_EQ(step(b, s, 1, 0), x2);
}
