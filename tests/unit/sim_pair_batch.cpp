// The batched contact kernel (sim/pair_batch.h) against the one-at-a-time kernel: every
// instruction set the CPU runs gives the same bits as the scalar pair_contact with Eigen
// vectors, for every valid law, sticking and sliding, fresh and rotated histories; and a bed
// stepped through the batched loop (one material) ends bit-identical to the same bed stepped
// through the one-by-one loop (two identical materials).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "contact_laws.h"
#include "hotbed/contact/contact_law.h"
#include "hotbed/contact/contact_law_builder.h"
#include "hotbed/contact/law_registry.h"
#include "hotbed/sim/dem_stepper.h"
#include "hotbed/sim/pair_batch.h"
#include "two_body_setup.h"

using namespace hotbed;
using namespace hotbed::sim;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A batch of overlapping pairs with random kinematics; half with a stored history large
// enough to slide.
PairBatch random_batch(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PairBatch b{};
  for (int t = 0; t < n; ++t) {
    const double r_i = 4e-4 + 1e-4 * (t % 2), r_j = 5e-4;
    const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 d = dir * (r_i + r_j) * (1.0 - 0.01 * (0.1 + std::abs(u(rng))));
    b.dx[t] = d.x(), b.dy[t] = d.y(), b.dz[t] = d.z();
    b.sum_r[t] = r_i + r_j, b.r_i[t] = r_i, b.r_j[t] = r_j;
    b.v_ix[t] = 0.1 * u(rng), b.v_iy[t] = 0.1 * u(rng), b.v_iz[t] = 0.1 * u(rng);
    b.v_jx[t] = 0.1 * u(rng), b.v_jy[t] = 0.1 * u(rng), b.v_jz[t] = 0.1 * u(rng);
    b.w_ix[t] = 50 * u(rng), b.w_iy[t] = 50 * u(rng), b.w_iz[t] = 50 * u(rng);
    b.w_jx[t] = 50 * u(rng), b.w_jy[t] = 50 * u(rng), b.w_jz[t] = 50 * u(rng);
    b.damping[t] = 1e-3 * (1.0 + u(rng) * 0.5);
    const double scale = t % 2 ? 1e-5 : 1e-9;  // sliding for the linear law / sticking
    b.sx[t] = scale * u(rng), b.sy[t] = scale * u(rng), b.sz[t] = scale * u(rng);
  }
  return b;
}

}  // namespace

TEST(PairBatch, EveryIsaEqualsTheScalarKernelBitForBit) {
  std::vector<Isa> isas{Isa::kBaseline};
  if (selected_isa() != Isa::kBaseline) isas.push_back(Isa::kAvx2);
  if (selected_isa() == Isa::kAvx512) isas.push_back(Isa::kAvx512);
  std::mt19937_64 rng(7);
  const int n = 61;  // not a multiple of any vector width: the remainder loop runs too
  for (const test_support::LawNames& names : test_support::kLaws) {
    const auto chosen = test_support::chosen_law(names);
    ASSERT_TRUE(chosen.has_value()) << names.normal << "/" << names.damping;
    const contact::LawChoice& law = chosen->law;
    const contact::PairCoefficients& c = chosen->coefficients;
    const PairBatch input = random_batch(rng, n);
    // The reference: the scalar kernel on Eigen vectors, one contact at a time.
    std::vector<contact::ContactForce> expected(n);
    std::vector<Vec3> expected_shear(n);
    contact::with_law(law, [&](auto chosen) {
      using Law = decltype(chosen);
      for (int t = 0; t < n; ++t) {
        const Vec3 d(input.dx[t], input.dy[t], input.dz[t]);
        const double dist2 = d.squaredNorm();
        const double inv = 1.0 / std::sqrt(dist2);
        Vec3 shear(input.sx[t], input.sy[t], input.sz[t]);
        expected[t] = contact::pair_contact<Law>(
            c, Vec3(d * inv), input.sum_r[t] - dist2 * inv, input.r_i[t], input.r_j[t],
            Vec3(input.v_ix[t], input.v_iy[t], input.v_iz[t]),
            Vec3(input.v_jx[t], input.v_jy[t], input.v_jz[t]),
            Vec3(input.w_ix[t], input.w_iy[t], input.w_iz[t]),
            Vec3(input.w_jx[t], input.w_jy[t], input.w_jz[t]), input.damping[t],
            contact::reduced_radius(input.r_i[t], input.r_j[t]), 1e-6, shear);
        expected_shear[t] = shear;
      }
    });
    for (Isa isa : isas) {
      PairBatch b = input;
      pair_batch_kernel(isa)(law, c, b, n, 1e-6);
      for (int t = 0; t < n; ++t) {
        for (int a = 0; a < 3; ++a) {
          const double f[] = {b.fx[t], b.fy[t], b.fz[t]};
          const double ti[] = {b.t_ix[t], b.t_iy[t], b.t_iz[t]};
          const double tj[] = {b.t_jx[t], b.t_jy[t], b.t_jz[t]};
          const double s[] = {b.sx[t], b.sy[t], b.sz[t]};
          ASSERT_TRUE(same_bits(f[a], expected[t].force_on_i[a]))
              << names.normal << "/" << names.damping << "/" << names.tangential << " "
              << isa_name(isa) << " contact " << t << " axis " << a;
          ASSERT_TRUE(same_bits(ti[a], expected[t].torque_on_i[a])) << isa_name(isa) << t;
          ASSERT_TRUE(same_bits(tj[a], expected[t].torque_on_j[a])) << isa_name(isa) << t;
          ASSERT_TRUE(same_bits(s[a], expected_shear[t][a])) << isa_name(isa) << t;
        }
      }
    }
  }
}

TEST(PairBatch, BatchedBedEqualsTheOneByOneBed) {
  // 400 spheres on a grid 1.1 mm apart in a 20 mm box, shaken at random and falling onto
  // the plate: contacts open, close and slide.
  auto run = [](int materials) {
    params::CaseParams p = test_support::dem_only_case();
    p.geometry.width = 0.02;
    p.geometry.height = 0.03;
    p.materials.resize(materials);  // identical materials: the one-by-one loop
    auto s = test_support::make_state(p);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 400; ++k) {
      const double r = k % 2 ? 0.5e-3 : 0.4e-3;
      const Vec3 x(0.6e-3 + 1.1e-3 * (k % 18), 5e-4, 0.6e-3 + 1.1e-3 * (k / 18));
      s.particles.add(x, Vec3(0.2 * u(rng), 0, 0.2 * u(rng)), Vec3(0, 100 * u(rng), 0), r, 920,
                      368.15, k % materials);
    }
    sim::DemStepper stepper(p, 1);
    stepper.prepare(s);
    for (int step = 0; step < 20000; ++step) stepper.step(s);
    return s;
  };
  const auto batched = run(1);
  const auto one_by_one = run(2);
  const auto a = batched.particles.index_by_id();
  const auto b = one_by_one.particles.index_by_id();
  EXPECT_GT(batched.ended_contact_times.size(), 1000u) << "the spheres must collide";
  EXPECT_EQ(batched.ended_contact_times, one_by_one.ended_contact_times);
  for (std::size_t id = 0; id < a.size(); ++id)
    for (int c = 0; c < 3; ++c) {
      ASSERT_TRUE(
          same_bits(batched.particles.position[a[id]][c], one_by_one.particles.position[b[id]][c]))
          << "sphere " << id;
      ASSERT_TRUE(same_bits(batched.particles.angular_velocity[a[id]][c],
                            one_by_one.particles.angular_velocity[b[id]][c]))
          << "sphere " << id;
    }
}
