// PHYSICS.md §9.2: with e = 1 and μ = 0 a box of spheres under gravity conserves its total
// energy (kinetic + gravitational + spring) to 1e-4 relative over 1e5 steps. Velocity Verlet
// is symplectic, so the error stays bounded; a wrong damping sign or a missing factor in the
// spring energy shows as a drift far above the bound. The kinetic energy alone must change by
// a large amount (it is exchanged with gravity), so the test cannot pass on a frozen box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hotbed/core/rng.h"
#include "two_body_setup.h"

using namespace hotbed;

namespace {

struct Energies {
  double kinetic = 0, potential = 0, spring = 0;
  double total() const { return kinetic + potential + spring; }
};

Energies energies(const sim::SimulationState& s, const params::CaseParams& p) {
  const auto& q = s.particles;
  Energies e;
  const double kn = p.contact.normal_stiffness;
  for (std::size_t i = 0; i < q.size(); ++i) {
    e.kinetic += 0.5 * q.mass[i] * q.velocity[i].squaredNorm() +
                 0.5 * q.inertia[i] * q.angular_velocity[i].squaredNorm();
    e.potential -= q.mass[i] * p.gravity.acceleration.dot(q.position[i]);
    const Vec3& x = q.position[i];
    const double r = q.radius[i];
    for (double overlap : {r - x.x(), r - (p.geometry.width - x.x()), r - x.y(),
                           r - (p.geometry.thickness - x.y()), r - x.z()})
      if (overlap > 0) e.spring += 0.5 * kn * overlap * overlap;
    for (std::size_t j = i + 1; j < q.size(); ++j) {
      const double overlap = q.radius[i] + q.radius[j] - (q.position[j] - x).norm();
      if (overlap > 0) e.spring += 0.5 * kn * overlap * overlap;
    }
  }
  return e;
}

}  // namespace

TEST(ElasticBox, TotalEnergyDriftBelow1e4Over1e5Steps) {
  params::CaseParams p = test_support::dem_only_case();
  p.contact.restitution = 1.0;
  p.contact.friction = 0.0;
  p.contact.wall_friction = 0.0;
  p.geometry.width = 0.006;
  p.geometry.thickness = 0.003;
  p.geometry.height = 0.02;
  auto s = test_support::make_state(p);
  Rng rng(42);
  // A 4 × 2 × 6 lattice of 0.8 mm spheres with random velocities, a 1 mm gap between them.
  for (int iz = 0; iz < 6; ++iz)
    for (int iy = 0; iy < 2; ++iy)
      for (int ix = 0; ix < 4; ++ix)
        s.particles.add(
            Vec3(0.0008 + 0.0014 * ix, 0.0008 + 0.0014 * iy, 0.0008 + 0.0014 * iz),
            Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)),
            Vec3::Zero(), 0.4e-3, 920, 368.15, 0);
  sim::DemStepper stepper(p, 2);
  stepper.prepare(s);
  const Energies start = energies(s, p);
  double worst = 0.0, ke_min = start.kinetic, ke_max = start.kinetic;
  for (int step = 1; step <= 100000; ++step) {
    stepper.step(s);
    if (step % 500 == 0) {
      const Energies now = energies(s, p);
      worst = std::max(worst, std::abs(now.total() - start.total()) / start.total());
      ke_min = std::min(ke_min, now.kinetic);
      ke_max = std::max(ke_max, now.kinetic);
    }
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(ke_max - ke_min, 0.1 * start.kinetic) << "the spheres must actually move and collide";
  RecordProperty("relative_energy_error", std::to_string(worst));
  std::printf("largest relative energy error: %.3e\n", worst);
}
