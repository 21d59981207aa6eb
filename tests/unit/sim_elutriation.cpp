// Spheres that leave through the open top (sim/elutriation.h): a free sphere above the outlet
// and an agglomerate whose centre of mass is above it are taken out of the state, with their
// records; everything kept beside the store (bodies, wall history) follows the survivors; a
// sphere above the outlet deposits no volume.
#include <gtest/gtest.h>

#include <vector>

#include "hotbed/bodies/multisphere_merge.h"
#include "hotbed/coupling/voidage_deposition.h"
#include "hotbed/sim/elutriation.h"

using namespace hotbed;

namespace {

constexpr double kOutlet = 0.02;  // bed height [m]
constexpr double kR = 0.5e-3;     // sphere radius [m]

// Six spheres, ids 0…5: 0 free in the bed; 1 free above the outlet; 2 + 3 a body whose centre
// (z = 20.5 mm) is above the outlet though sphere 2 is below it; 4 + 5 a body whose centre
// (19.8 mm) is below the outlet though sphere 5 is above it. Sphere k's wall history is k.
sim::SimulationState six_spheres() {
  sim::SimulationState s(Vec3::Zero(), Vec3(0.01, 0.001, kOutlet), 0.1e-3);
  const std::vector<double> z = {0.005, 0.021, 0.0200, 0.0210, 0.0193, 0.0203};
  for (std::size_t k = 0; k < z.size(); ++k)
    s.particles.add(Vec3(0.002 + 0.001 * static_cast<double>(k), 0.0005, z[k]), Vec3::Zero(),
                    Vec3::Zero(), kR, 1000.0 + 100.0 * static_cast<double>(k), 370.0 + k, 0);
  s.particles.position[3].x() = s.particles.position[2].x();  // 2 and 3 touch, one above
  s.particles.position[5].x() = s.particles.position[4].x();  // the other, as do 4 and 5
  s.reset_wall_history();
  for (std::size_t k = 0; k < 6; ++k)
    for (int w = 0; w < contact::kWallSlots; ++w)
      s.walls.shear[w][k] = Vec3::Constant(static_cast<double>(k));
  EXPECT_TRUE(bodies::merge(s.bodies, s.particles, 2, 3).ok());
  EXPECT_TRUE(bodies::merge(s.bodies, s.particles, 4, 5).ok());
  s.time = 1.25;
  return s;
}

TEST(Elutriation, FreeSpheresAndBodiesAboveTheOutletLeaveWhole) {
  sim::SimulationState s = six_spheres();
  const double mass_before = [&] {
    double m = 0.0;
    for (double mi : s.particles.mass) m += mi;
    return m;
  }();
  ASSERT_GT(s.bodies.position[0].z(), 0.0);
  const std::vector<std::int32_t> new_of_old = sim::remove_elutriated(s, kOutlet);

  EXPECT_EQ(new_of_old, (std::vector<std::int32_t>{0, -1, -1, -1, 1, 2}));
  EXPECT_EQ(s.particles.id, (std::vector<std::int32_t>{0, 4, 5}));
  ASSERT_EQ(s.bodies.size(), 1u) << "the body below the outlet stays, whole";
  EXPECT_EQ(s.bodies.member_particle, (std::vector<std::int32_t>{1, 2}));
  EXPECT_EQ(s.particles.body, (std::vector<std::int32_t>{-1, 0, 0}));
  EXPECT_TRUE(s.bodies.check(s.particles).ok());
  for (std::size_t k = 0; k < 3; ++k)  // each survivor keeps its own wall history
    EXPECT_EQ(s.walls.shear[0][k].x(), static_cast<double>(s.particles.id[k]));
  EXPECT_EQ(s.walls.spheres(), 3u);

  ASSERT_EQ(s.elutriated.size(), 3u);
  double mass_left = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const particles::ElutriatedSphere& e = s.elutriated[k];
    EXPECT_EQ(e.id, static_cast<std::int32_t>(k + 1)) << "in id order";
    EXPECT_EQ(e.time, 1.25);
    EXPECT_EQ(e.temperature, 370.0 + static_cast<double>(k + 1));
    EXPECT_DOUBLE_EQ(e.mass,
                     (1000.0 + 100.0 * static_cast<double>(k + 1)) * coupling::sphere_volume(kR));
    mass_left += e.mass;
  }
  double mass_kept = 0.0;
  for (double m : s.particles.mass) mass_kept += m;
  EXPECT_DOUBLE_EQ(mass_kept + mass_left, mass_before) << "no mass is lost or made";
  EXPECT_DOUBLE_EQ(sim::elutriated_mass(s), mass_left);
}

TEST(Elutriation, NothingAboveTheOutletChangesNothing) {
  sim::SimulationState s = six_spheres();
  EXPECT_FALSE(sim::remove_elutriated(s, 1.0).size());
  EXPECT_EQ(s.particles.size(), 6u);
  EXPECT_EQ(s.bodies.size(), 2u);
  EXPECT_TRUE(s.elutriated.empty());
}

TEST(Elutriation, IdOrderSkipsTheSpheresThatLeft) {
  sim::SimulationState s = six_spheres();
  sim::remove_elutriated(s, kOutlet);
  // Reverse the memory order: the snapshot order is still by id.
  const std::vector<std::int32_t> reversed = {2, 1, 0};
  s.particles.permute(reversed);
  EXPECT_EQ(s.particles.index_by_id(), (std::vector<std::int32_t>{2, 1, 0}));
}

TEST(Elutriation, ASphereAboveTheOutletDepositsNothing) {
  const gas::GasGrid g{1, 2, 0.002, 0.004, 0.001};  // two 2 × 2 mm cells, 1 mm thick
  particles::ParticleStore p;
  p.add(Vec3(0.001, 0.0005, 0.0041), Vec3::Zero(), Vec3::Zero(), kR, 900.0, 370.0, 0);
  std::vector<double> voidage;
  coupling::deposit_voidage(g, p, voidage);
  EXPECT_EQ(voidage, (std::vector<double>{1.0, 1.0})) << "above the outlet: not in the gas";
}

}  // namespace
