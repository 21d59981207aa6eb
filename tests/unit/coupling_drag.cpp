// Gidaspow / Huilin–Gidaspow drag kernels and the two-way DragCoupling (PHYSICS.md §3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "hotbed/coupling/drag_coupling.h"
#include "hotbed/coupling/drag_gidaspow.h"
#include "hotbed/coupling/drag_model.h"
#include "hotbed/coupling/voidage_deposition.h"

using namespace hotbed;
using namespace hotbed::coupling;

namespace {

// Table 2 gas (μ) with the ideal-gas density of air at 110 °C; 1 mm spheres.
constexpr double kRho = 0.9213;  // [kg/m³]
constexpr double kMu = 1.85e-5;  // [Pa s]
constexpr double kD = 1e-3;      // [m]
constexpr double kPiTest = 3.14159265358979323846;

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace

// ---------------------------------------------------------------------------------------------
// Kernels against hand values.

TEST(DragKernels, ErgunAtHalfVoidage) {
  // ε = 0.5, |slip| = 0.5 m/s:
  //   150 (0.5)² 1.85e-5 / (0.5² 1e-6)        = 2775
  //   1.75 · 0.9213 · 0.5 · 0.5 / (0.5 · 1e-3) = 806.1375
  EXPECT_NEAR(ergun_beta(0.5, 0.5, kD, kRho, kMu), 2775.0 + 806.1375, 1e-9);
  EXPECT_NEAR(ergun_beta(0.5, 0.5, kD, kRho, kMu), 3581.1375, 1e-9);
  EXPECT_NEAR(gidaspow_beta(0.5, 0.5, kD, kRho, kMu), 3581.1375, 1e-9);
  // The cancelled form is β/(1−ε): 7162.275.
  EXPECT_NEAR(ergun_beta_per_solid_fraction(0.5, 0.5, kD, kRho, kMu), 7162.275, 1e-9);
}

TEST(DragKernels, WenYuBelowRe1000) {
  // ε = 0.9, |slip| = 1 m/s: Re = 0.9213 · 1e-3 · 0.9 · 1 / 1.85e-5 = 44.82
  // C_D = 24 (1 + 0.15 · 44.82^0.687)/44.82 = 1.63041899
  // ε^−2.65 = 1.32207883;  β = 0.75 · 1.63041899 · 0.9213 · 0.1 · 1 · 1.32207883 / 1e-3
  EXPECT_NEAR(particle_reynolds(0.9, 1.0, kD, kRho, kMu), 44.82, 1e-11);
  EXPECT_NEAR(wen_yu_drag_coefficient(44.82), 1.6304189894992203, 1e-12);
  EXPECT_NEAR(std::pow(0.9, -2.65), 1.3220788266842707, 1e-14);
  EXPECT_NEAR(rel(wen_yu_beta(0.9, 1.0, kD, kRho, kMu), 148.9425926866234), 0.0, 1e-12);
  EXPECT_NEAR(rel(gidaspow_beta(0.9, 1.0, kD, kRho, kMu), 148.9425926866234), 0.0, 1e-12);
}

TEST(DragKernels, WenYuAboveRe1000) {
  // ε = 0.9, |slip| = 30 m/s: Re = 1344.6 ≥ 1000, C_D = 0.44
  // β = 0.75 · 0.44 · 0.9213 · 0.1 · 30 · 1.32207883 / 1e-3 = 1205.85091
  EXPECT_NEAR(particle_reynolds(0.9, 30.0, kD, kRho, kMu), 1344.6, 1e-9);
  EXPECT_DOUBLE_EQ(wen_yu_drag_coefficient(1344.6), 0.44);
  EXPECT_NEAR(rel(wen_yu_beta(0.9, 30.0, kD, kRho, kMu), 1205.850910793976), 0.0, 1e-12);
}

TEST(DragKernels, GidaspowJumpsAtTheSwitch) {
  const double below = std::nextafter(kGidaspowSwitchVoidage, 0.0);
  // ε = 0.8, 0.75 m/s, 1 mm: Ergun 475.70 against Wen–Yu 383.10, ratio 1.24174.
  EXPECT_NEAR(gidaspow_beta(below, 0.75, kD, kRho, kMu), ergun_beta(below, 0.75, kD, kRho, kMu),
              0.0);
  EXPECT_EQ(gidaspow_beta(0.8, 0.75, kD, kRho, kMu), wen_yu_beta(0.8, 0.75, kD, kRho, kMu));
  const double ratio =
      gidaspow_beta(below, 0.75, kD, kRho, kMu) / gidaspow_beta(0.8, 0.75, kD, kRho, kMu);
  EXPECT_NEAR(ratio, 1.2417387959624324, 1e-9);
  // PHYSICS.md §3: up to ≈ 1.5 in the slip range of the paper bed.
  for (double d : {0.8e-3, 1e-3}) {
    for (double slip : {0.01, 0.1, 0.19, 0.5, 0.75, 1.5}) {
      const double q =
          gidaspow_beta(below, slip, d, kRho, kMu) / gidaspow_beta(0.8, slip, d, kRho, kMu);
      EXPECT_GT(q, 1.0) << d << " " << slip;
      EXPECT_LT(q, 1.5) << d << " " << slip;
    }
  }
}

TEST(DragKernels, HuilinBlendIsContinuousAtTheSwitch) {
  EXPECT_EQ(huilin_gidaspow_blend(0.8), 0.5);
  EXPECT_LT(huilin_gidaspow_blend(0.5), 0.005);  // Ergun dominates in the packed bed
  EXPECT_GT(huilin_gidaspow_blend(1.0), 0.98);   // Wen–Yu in the freeboard
  const double s = 0.75;
  EXPECT_NEAR(rel(huilin_gidaspow_beta(0.8, s, kD, kRho, kMu),
                  0.5 * (ergun_beta(0.8, s, kD, kRho, kMu) + wen_yu_beta(0.8, s, kD, kRho, kMu))),
              0.0, 1e-14);
  const double up = huilin_gidaspow_beta(0.8 + 1e-9, s, kD, kRho, kMu);
  const double down = huilin_gidaspow_beta(0.8 - 1e-9, s, kD, kRho, kMu);
  EXPECT_LT(rel(up, down), 1e-6);
  // The same probe sees plain Gidaspow's jump.
  EXPECT_GT(
      rel(gidaspow_beta(0.8 - 1e-9, s, kD, kRho, kMu), gidaspow_beta(0.8 + 1e-9, s, kD, kRho, kMu)),
      0.2);
}

TEST(DragKernels, ZeroSlipGivesZeroForceAndFiniteBeta) {
  for (double eps : {0.3, 0.5, 0.79, 0.8, 0.9, 0.999, 1.0}) {
    for (const auto& m : kDragModels) {
      const double beta = m.beta(eps, 0.0, kD, kRho, kMu);
      const double gamma = m.beta_per_solid_fraction(eps, 0.0, kD, kRho, kMu);
      EXPECT_TRUE(std::isfinite(beta)) << m.name << " " << eps;
      EXPECT_TRUE(std::isfinite(gamma)) << m.name << " " << eps;
      EXPECT_GT(gamma, 0.0);
      const Vec3 f = drag_force(gamma, 5e-10, Vec3::Zero());
      EXPECT_EQ(f, Vec3::Zero());
    }
  }
  // Stokes limit of Wen–Yu: β = 18 μ (1−ε) ε^−3.65 / d² = 48.9169166 at ε = 0.9.
  EXPECT_NEAR(rel(wen_yu_beta(0.9, 0.0, kD, kRho, kMu), 48.916916587318006), 0.0, 1e-12);
  // ... and the limit is continuous: at 1e-12 m/s only 0.15 Re^0.687 ≈ 1.2e-8 differs.
  EXPECT_NEAR(rel(wen_yu_beta(0.9, 1e-12, kD, kRho, kMu), 48.916916587318006), 0.0, 2e-8);
}

TEST(DragKernels, CancelledFormIsBetaOverSolidFractionAndFiniteAtOne) {
  for (const auto& m : kDragModels) {
    for (double eps : {0.3, 0.45, 0.7, 0.8, 0.85, 0.95, 0.9999}) {
      for (double slip : {0.0, 0.3, 1.2, 40.0}) {
        const double beta = m.beta(eps, slip, kD, kRho, kMu);
        const double gamma = m.beta_per_solid_fraction(eps, slip, kD, kRho, kMu);
        EXPECT_NEAR(rel((1.0 - eps) * gamma, beta), 0.0, 1e-11) << m.name << eps << " " << slip;
      }
    }
  }
  // Lone 1 mm sphere, ε = 1, 1 m/s: Re = 49.8, C_D = 1.54135149, γ = 0.75 C_D ρ |s|/d.
  EXPECT_NEAR(rel(wen_yu_beta_per_solid_fraction(1.0, 1.0, kD, kRho, kMu), 1065.0353455921147), 0.0,
              1e-12);
  EXPECT_EQ(wen_yu_beta(1.0, 1.0, kD, kRho, kMu), 0.0);
}

TEST(DragKernels, FixedBedIdentity) {
  // N equal spheres filling a cell uniformly: ε = 1 − N V_p/V_c, and Σ f = β (U − V) V_c
  // because Σ V_p/(1−ε) = V_c.
  const double vc = 3e-3 * 3e-3 * 1e-3;
  const double vp = 4.0 / 3.0 * kPiTest * 1.25e-10;
  const Vec3 slip(0.05, 0.0, 0.4);
  for (int n : {3, 8, 11}) {
    const double eps = 1.0 - n * vp / vc;
    for (const auto& m : kDragModels) {
      Vec3 sum = Vec3::Zero();
      const double gamma = m.beta_per_solid_fraction(eps, slip.norm(), kD, kRho, kMu);
      for (int i = 0; i < n; ++i) sum += drag_force(gamma, vp, slip);
      const Vec3 expected = m.beta(eps, slip.norm(), kD, kRho, kMu) * slip * vc;
      EXPECT_LT((sum - expected).norm() / expected.norm(), 1e-13) << m.name << " " << n;
    }
  }
}

TEST(DragModelRegistry, SelectsByEnumAndClampsVoidage) {
  EXPECT_EQ(drag_model_entry(params::DragModel::kGidaspow).name, "gidaspow");
  EXPECT_EQ(drag_model_entry(params::DragModel::kGidaspow).beta, &gidaspow_beta);
  EXPECT_EQ(drag_model_entry(params::DragModel::kHuilinGidaspow).name, "huilin_gidaspow");
  EXPECT_EQ(drag_model_entry(params::DragModel::kHuilinGidaspow).beta_per_solid_fraction,
            &huilin_gidaspow_beta_per_solid_fraction);
  EXPECT_EQ(drag_voidage(0.1, 0.3), 0.3);
  EXPECT_EQ(drag_voidage(-2.0, 0.3), 0.3);
  EXPECT_EQ(drag_voidage(0.55, 0.3), 0.55);
  EXPECT_EQ(drag_voidage(1.0 + 1e-12, 0.3), 1.0);
  EXPECT_EQ(drag_voidage(std::numeric_limits<double>::quiet_NaN(), 0.3), 0.3);
}

// ---------------------------------------------------------------------------------------------
// DragCoupling.

namespace {

/// Uniform interstitial gas (u, w) on every face, ε deposited from `p`.
gas::GasField uniform_gas(const gas::GasGrid& g, const particles::ParticleStore& p, double u,
                          double w) {
  gas::GasField f(g, 101325.0, 383.15);
  std::fill(f.u.begin(), f.u.end(), u);
  std::fill(f.w.begin(), f.w.end(), w);
  deposit_voidage(g, p, f.voidage);
  return f;
}

/// A dense random bed in the lower part of the paper grid, 1 and 0.8 mm, random velocities;
/// every tenth sphere a member of an agglomerate.
particles::ParticleStore random_bed(std::uint64_t seed, int n) {
  const gas::GasGrid g;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, g.width), uz(0.0, 0.04), uv(-0.3, 0.3);
  particles::ParticleStore p;
  for (int i = 0; i < n; ++i) {
    const double r = (i % 2 == 0) ? 5e-4 : 4e-4;
    p.add(Vec3(ux(rng), 5e-4, uz(rng)), Vec3(uv(rng), 0.1 * uv(rng), uv(rng)), Vec3::Zero(), r,
          920.0, 368.15, 0);
    if (i % 10 == 0) p.body[i] = i / 10;
  }
  return p;
}

void zero_forces(particles::ParticleStore& p) { p.force.assign(p.size(), Vec3::Zero()); }

}  // namespace

TEST(DragCoupling, ForceOnALoneSphereInUpflow) {
  const gas::GasGrid g;
  particles::ParticleStore p;
  p.add(Vec3(0.03, 5e-4, 0.1), Vec3::Zero(), Vec3::Zero(), 5e-4, 920.0, 368.15, 0);
  gas::GasField f(g, 101325.0, 383.15);  // ε = 1 (the sphere is not deposited here)
  std::fill(f.w.begin(), f.w.end(), 1.0);
  DragCoupling c(g, kRho, kMu, params::DragModel::kGidaspow, 0.3);
  c.freeze(f, p);
  c.add_drag(p, 1e-6);
  // f = 0.75 C_D ρ |s|/d · V_p · s = 5.576512e-7 N upward (≈ ½ C_D ρ A s²).
  EXPECT_NEAR(rel(p.force[0].z(), 5.576512029209425e-07), 0.0, 1e-12);
  EXPECT_EQ(p.force[0].x(), 0.0);
  EXPECT_GT(p.force[0].z(), 0.0) << "gas rising past a sphere at rest pushes it up";
  EXPECT_EQ(p.gas_velocity[0], Vec3(0.0, 0.0, 1.0));
  // A sphere rising faster than the gas is held back.
  p.velocity[0] = Vec3(0, 0, 3.0);
  zero_forces(p);
  c.freeze(f, p);
  c.add_drag(p, 1e-6);
  EXPECT_LT(p.force[0].z(), 0.0);
}

TEST(DragCoupling, SubStepsUseTheFrozenCoefficientWithTheCurrentVelocity) {
  const gas::GasGrid g;
  particles::ParticleStore p = random_bed(3, 500);
  const gas::GasField f = uniform_gas(g, p, 0.1, 0.9);
  DragCoupling c(g, kRho, kMu, params::DragModel::kHuilinGidaspow, 0.3);
  c.freeze(f, p);
  const std::vector<double> frozen = p.drag_coefficient;
  for (std::size_t i = 0; i < p.size(); ++i)
    p.velocity[i] = 0.5 * p.velocity[i] + Vec3(0.0, 0.0, 0.2);  // the spheres moved on
  zero_forces(p);
  c.add_drag(p, 1e-6);
  EXPECT_EQ(p.drag_coefficient, frozen) << "a sub-step does not re-evaluate the drag law";
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_GT(frozen[i], 0.0);
    const Vec3 expected = frozen[i] * (Vec3(0.1, 0.0, 0.9) - p.velocity[i]);
    EXPECT_LT((p.force[i] - expected).norm(), 1e-15 * expected.norm() + 1e-30) << i;
  }
}

TEST(DragCoupling, AgglomerateMembersFeelDragWithTheirOwnVelocity) {
  const gas::GasGrid g;
  particles::ParticleStore p;
  p.add(Vec3(0.02, 5e-4, 0.05), Vec3(0.1, 0, -0.2), Vec3::Zero(), 5e-4, 920.0, 368.15, 0);
  p.add(Vec3(0.02, 5e-4, 0.05), Vec3(0.1, 0, -0.2), Vec3::Zero(), 5e-4, 920.0, 368.15, 0);
  p.body[1] = 0;  // a member: its velocity in the store is already V + ω × d_k
  const gas::GasField f = uniform_gas(g, p, 0.0, 0.8);
  DragCoupling c(g, kRho, kMu, params::DragModel::kHuilinGidaspow, 0.3);
  c.freeze(f, p);
  c.add_drag(p, 1e-6);
  EXPECT_EQ(p.force[0], p.force[1]);
  EXPECT_GT(p.force[0].norm(), 0.0);
}

TEST(DragCoupling, FixedBedInOneCell) {
  // One 3 × 3 × 1 mm cell holding 8 spheres of 1 mm: ε = 1 − 8 V_p/V_c = 0.5346; the total
  // drag is β (U − V) V_c with the deposited ε.
  gas::GasGrid g;
  g.nx = 1;
  g.nz = 1;
  g.width = 3e-3;
  g.height = 3e-3;
  particles::ParticleStore p;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u01(0.0, 3e-3);
  const Vec3 v(0.01, 0.0, -0.02);
  for (int i = 0; i < 8; ++i)
    p.add(Vec3(u01(rng), 5e-4, u01(rng)), v, Vec3::Zero(), 5e-4, 920.0, 368.15, 0);
  const gas::GasField f = uniform_gas(g, p, 0.1, 0.6);
  const double eps = f.voidage[0];
  EXPECT_NEAR(eps, 1.0 - 8.0 * 4.0 / 3.0 * kPiTest * 1.25e-10 / 9e-9, 1e-14);
  const Vec3 slip = Vec3(0.1, 0.0, 0.6) - v;
  for (auto model : {params::DragModel::kGidaspow, params::DragModel::kHuilinGidaspow}) {
    DragCoupling c(g, kRho, kMu, model, 0.3);
    c.freeze(f, p);
    const Vec3 expected =
        drag_model_entry(model).beta(eps, slip.norm(), kD, kRho, kMu) * slip * g.cell_volume();
    EXPECT_LT((c.total_drag(p) - expected).norm() / expected.norm(), 1e-13);
  }
}

TEST(DragCoupling, ReactionOnTheGasIsEqualAndOpposite) {
  const gas::GasGrid g;
  for (auto model : {params::DragModel::kGidaspow, params::DragModel::kHuilinGidaspow}) {
    particles::ParticleStore p = random_bed(17, 4000);
    const double u = 0.3, w = 1.2;
    const gas::GasField f = uniform_gas(g, p, u, w);
    // The bed spans the Ergun and Wen–Yu branches and reaches the floor.
    const auto [lo, hi] = std::minmax_element(f.voidage.begin(), f.voidage.end());
    EXPECT_LT(*lo, 0.6);
    EXPECT_EQ(*hi, 1.0);
    DragCoupling c(g, kRho, kMu, model, 0.3);
    ASSERT_TRUE(c.compatible(f));
    c.freeze(f, p);
    const Vec3 total = c.total_drag(p);
    c.add_drag(p, 2e-6);
    Vec3 on_particles = Vec3::Zero();
    for (const auto& fi : p.force) on_particles += fi;
    EXPECT_LT((on_particles - total).norm(), 1e-12 * on_particles.norm());
    const gas::MomentumExchange e = c.exchange(p, 2e-6);
    double gx = 0.0, gz = 0.0;  // Σ_c V_c K_c (U − V̄_c): what the gas loses
    for (std::size_t cell = 0; cell < g.cells(); ++cell) {
      gx += g.cell_volume() * (e.coefficient[cell] * u - e.particle_momentum_x[cell]);
      gz += g.cell_volume() * (e.coefficient[cell] * w - e.particle_momentum_z[cell]);
    }
    EXPECT_GT(total.z(), 0.0);
    EXPECT_NEAR(gx / total.x(), 1.0, 1e-10);
    EXPECT_NEAR(gz / total.z(), 1.0, 1e-10);
  }
}

TEST(DragCoupling, ExchangeTakesTheSubStepMeanVelocity) {
  const gas::GasGrid g;
  particles::ParticleStore a = random_bed(21, 2000);
  const gas::GasField f = uniform_gas(g, a, 0.0, 0.9);
  DragCoupling c(g, kRho, kMu, params::DragModel::kHuilinGidaspow, 0.3);
  c.freeze(f, a);
  particles::ParticleStore mean = a;  // the velocities the exchange must average to
  const double dt1 = 1e-7, dt2 = 3e-7;
  const std::vector<Vec3> v1 = a.velocity;
  c.add_drag(a, dt1);
  for (std::size_t i = 0; i < a.size(); ++i)
    a.velocity[i] = -0.5 * a.velocity[i] + Vec3(0.0, 0.0, 0.05);
  for (std::size_t i = 0; i < a.size(); ++i)
    mean.velocity[i] = (dt1 * v1[i] + dt2 * a.velocity[i]) / (dt1 + dt2);
  c.add_drag(a, dt2);
  const gas::MomentumExchange averaged = c.exchange(a, dt1 + dt2);
  const gas::MomentumExchange expected = c.exchange(mean, 0.0);  // current velocities
  const double kmax = *std::max_element(expected.coefficient.begin(), expected.coefficient.end());
  ASSERT_GT(kmax, 0.0);
  for (std::size_t cell = 0; cell < g.cells(); ++cell) {
    EXPECT_EQ(averaged.coefficient[cell], expected.coefficient[cell]);
    EXPECT_NEAR(averaged.particle_momentum_x[cell], expected.particle_momentum_x[cell],
                1e-12 * kmax);
    EXPECT_NEAR(averaged.particle_momentum_z[cell], expected.particle_momentum_z[cell],
                1e-12 * kmax);
  }
  c.freeze(f, a);  // a new CFD step starts a new sum
  for (const Vec3& sum : a.velocity_sum) EXPECT_EQ(sum, Vec3::Zero());
}

TEST(DragCoupling, ResultsDoNotDependOnTheThreadCount) {
#ifdef _OPENMP
  const gas::GasGrid g;
  particles::ParticleStore p1 = random_bed(33, 3000);
  particles::ParticleStore p2 = p1;
  const gas::GasField f = uniform_gas(g, p1, 0.02, 0.7);
  DragCoupling c(g, kRho, kMu, params::DragModel::kGidaspow, 0.3);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  c.freeze(f, p1);
  c.add_drag(p1, 1e-7);
  omp_set_num_threads(std::max(2, threads));
  c.freeze(f, p2);
  c.add_drag(p2, 1e-7);
  omp_set_num_threads(threads);
  EXPECT_EQ(p1.force, p2.force);
  EXPECT_EQ(p1.drag_coefficient, p2.drag_coefficient);
  EXPECT_EQ(c.exchange(p1, 1e-7).coefficient, c.exchange(p2, 1e-7).coefficient);
  EXPECT_EQ(c.exchange(p1, 1e-7).particle_momentum_z, c.exchange(p2, 1e-7).particle_momentum_z);
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

TEST(DragCoupling, CompatibilityChecksTheGrid) {
  const gas::GasGrid g;
  DragCoupling c(g, kRho, kMu, params::DragModel::kGidaspow, 0.3);
  EXPECT_TRUE(c.compatible(gas::GasField(g, 101325.0, 383.15)));
  gas::GasGrid other = g;
  other.nz = 40;
  EXPECT_FALSE(c.compatible(gas::GasField(other, 101325.0, 383.15)));
}
