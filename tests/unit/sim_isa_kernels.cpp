// The vector passes over the spheres (sim/plate_walls.h, sim/sphere_passes.h) against the
// one-sphere-at-a-time code they replace: every instruction set the CPU runs gives the same
// bits, for every valid law, for spheres on and off the plate, sticking and sliding, free
// spheres and members of a body.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "contact_laws.h"
#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/contact_law_builder.h"
#include "hotbed/contact/law_registry.h"
#include "hotbed/contact/wall_history.h"
#include "hotbed/contact/walls.h"
#include "hotbed/particles/particle_store.h"
#include "hotbed/sim/plate_walls.h"
#include "hotbed/sim/sphere_passes.h"

using namespace hotbed;
using namespace hotbed::sim;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same(const Vec3& a, const Vec3& b, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(same_bits(a[k], b[k])) << what << " axis " << k;
}

std::vector<Isa> isas() {
  std::vector<Isa> all{Isa::kBaseline};
  if (selected_isa() != Isa::kBaseline) all.push_back(Isa::kAvx2);
  if (selected_isa() == Isa::kAvx512) all.push_back(Isa::kAvx512);
  return all;
}

// 61 spheres (not a multiple of any vector width) in a 1 mm gap, some pressed into the plate
// at y = 0, some clear of it; random motion, forces already summed, and histories.
particles::ParticleStore random_spheres(std::mt19937_64& rng, std::vector<double>& damping) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  particles::ParticleStore p;
  for (int i = 0; i < 61; ++i) {
    const double r = i % 2 ? 5e-4 : 4e-4;
    const double y = r * (1.0 + 0.02 * u(rng));  // about half overlap the plate
    p.add(Vec3(1e-3 * i, y, 2e-3), Vec3(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)),
          Vec3(50 * u(rng), 50 * u(rng), 50 * u(rng)), r, 920, 370, 0);
    p.force[i] = Vec3(1e-3 * u(rng), 1e-3 * u(rng), 1e-3 * u(rng));
    p.torque[i] = Vec3(1e-7 * u(rng), 1e-7 * u(rng), 1e-7 * u(rng));
    damping.push_back(1e-3 * (1.0 + 0.5 * u(rng)));
  }
  return p;
}

}  // namespace

TEST(PlateWalls, EveryIsaEqualsTheScalarPlaneContactBitForBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const contact::Wall plate{1, 0.0, -1.0};  // y = 0, bounding y from below
  const double dt = 1e-6;
  for (const test_support::LawNames& names : test_support::kLaws) {
    const auto chosen = test_support::chosen_law(names);
    ASSERT_TRUE(chosen.has_value()) << names.normal << "/" << names.damping;
    const contact::LawChoice& law = chosen->law;
    const contact::PairCoefficients& c = chosen->coefficients;
    std::vector<double> damping;
    const particles::ParticleStore start = random_spheres(rng, damping);
    contact::WallHistory start_history;
    start_history.reset(start.size());
    for (std::size_t i = 0; i < start.size(); ++i) {
      const double scale = i % 3 ? 1e-9 : 1e-5;  // sticking, or enough to slide
      start_history.shear[2][i] = Vec3(scale * u(rng), 0.0, scale * u(rng));
      start_history.touching[2][i] = 1;  // off the plate now: the contact just opened
    }
    // The reference: the scalar plane contact on Eigen vectors, one sphere at a time.
    particles::ParticleStore expected = start;
    contact::WallHistory expected_history = start_history;
    contact::with_law(law, [&](auto chosen) {
      using Law = decltype(chosen);
      for (std::size_t i = 0; i < expected.size(); ++i) {
        const double r = expected.radius[i];
        const double overlap = contact::wall_overlap(plate, expected.position[i].y(), r);
        if (overlap <= 0.0) {
          expected_history.clear(2, i);
          continue;
        }
        Vec3 shear = expected_history.shear[2][i], f = expected.force[i], tq = expected.torque[i];
        contact::plane_contact<Law, 1>(c, plate.outward, overlap, r, damping[i],
                                       expected.velocity[i], expected.angular_velocity[i], dt,
                                       shear, f, tq);
        expected_history.shear[2][i] = shear;
        expected_history.touching[2][i] = 1;
        expected.force[i] = f;
        expected.torque[i] = tq;
      }
    });
    for (Isa isa : isas()) {
      particles::ParticleStore p = start;
      contact::WallHistory h = start_history;
      const PlateSpheres spheres{SphereColumns::of(p),
                                 damping.data(),
                                 h.shear[2].x.data(),
                                 h.shear[2].y.data(),
                                 h.shear[2].z.data(),
                                 h.touching[2].data(),
                                 0,
                                 static_cast<int>(p.size())};
      plate_wall_kernel(isa)(law, c, plate, spheres, dt);
      const std::string what = std::string(names.tangential) + "/" + names.damping + " " +
                               std::string(isa_name(isa)) + " sphere ";
      for (std::size_t i = 0; i < p.size(); ++i) {
        expect_same(p.force[i], expected.force[i], what + std::to_string(i) + " force");
        expect_same(p.torque[i], expected.torque[i], what + std::to_string(i) + " torque");
        expect_same(h.shear[2][i], expected_history.shear[2][i], what + std::to_string(i));
        EXPECT_EQ(h.touching[2][i], expected_history.touching[2][i]) << what << i;
      }
      EXPECT_GT(h.contacts(), 10);  // both kinds were there
      EXPECT_LT(h.contacts(), 51);
    }
  }
}

TEST(SpherePasses, EveryIsaEqualsTheScalarVerletKicksBitForBit) {
  std::mt19937_64 rng(5);
  std::vector<double> damping;
  particles::ParticleStore start = random_spheres(rng, damping);
  for (std::size_t i = 0; i < start.size(); i += 4) start.body[i] = 0;  // members stay put
  const double dt = 2e-6, half = 0.5 * dt;
  const Vec3 g(0.0, 0.0, -9.81);
  Vec3Column x_build = start.position;
  x_build[7] = x_build[7] + Vec3(0.0, 0.0, 1e-3);  // far from where the list saw it
  const double limit2 = 0.25 * 1e-4 * 1e-4;
  for (Isa isa : isas()) {
    const SpherePassKernels kernels = sphere_pass_kernels(isa);
    for (const bool kick : {true, false}) {
      particles::ParticleStore p = start, expected = start;
      bool expected_far = false;
      for (std::size_t i = 0; i < expected.size(); ++i) {
        if (expected.body[i] >= 0) continue;
        Vec3 v = expected.velocity[i], x = expected.position[i], w = expected.angular_velocity[i];
        add_scaled(v, half / expected.mass[i], expected.force[i]);
        add_scaled(x, dt, v);
        add_scaled(w, half / expected.inertia[i], expected.torque[i]);
        expected.velocity[i] = v;
        expected.position[i] = x;
        expected.angular_velocity[i] = w;
        expected_far = expected_far || (x - x_build[i]).squaredNorm() > limit2;
      }
      const SphereColumns columns = SphereColumns::of(p);
      const DriftCheck check{x_build.x.data(), x_build.y.data(), x_build.z.data(), limit2, 1.0};
      const int n = static_cast<int>(p.size());
      EXPECT_EQ(kernels.first_half(columns, check, 0, n, dt), expected_far);
      EXPECT_TRUE(expected_far);
      for (std::size_t i = 0; i < expected.size(); ++i) {
        Vec3 f = expected.force[i];
        add_scaled(f, expected.mass[i], g);
        expected.force[i] = f;
        if (kick && expected.body[i] < 0) {
          Vec3 v = expected.velocity[i], w = expected.angular_velocity[i];
          add_scaled(v, half / expected.mass[i], f);
          add_scaled(w, half / expected.inertia[i], expected.torque[i]);
          expected.velocity[i] = v;
          expected.angular_velocity[i] = w;
        }
      }
      kernels.gravity_and_kick(columns, g.data(), kick, 0, n, dt);
      const std::string what = std::string(isa_name(isa)) + (kick ? " kick" : " no kick");
      for (std::size_t i = 0; i < p.size(); ++i) {
        expect_same(p.position[i], expected.position[i], what + " x " + std::to_string(i));
        expect_same(p.velocity[i], expected.velocity[i], what + " v " + std::to_string(i));
        expect_same(p.angular_velocity[i], expected.angular_velocity[i], what + " w");
        expect_same(p.force[i], expected.force[i], what + " f " + std::to_string(i));
      }
    }
    // The kick alone, after the drag: free spheres only.
    particles::ParticleStore p = start, expected = start;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (expected.body[i] >= 0) continue;
      Vec3 v = expected.velocity[i];
      add_scaled(v, half / expected.mass[i], expected.force[i]);
      expected.velocity[i] = v;
      Vec3 w = expected.angular_velocity[i];
      add_scaled(w, half / expected.inertia[i], expected.torque[i]);
      expected.angular_velocity[i] = w;
    }
    kernels.kick(SphereColumns::of(p), 0, static_cast<int>(p.size()), dt);
    for (std::size_t i = 0; i < p.size(); ++i) {
      expect_same(p.velocity[i], expected.velocity[i], "kick v " + std::to_string(i));
      expect_same(p.angular_velocity[i], expected.angular_velocity[i], "kick w");
    }
  }
}
