// The lumped particle heating kernel and the two-way HeatCoupling (heat_coupling.h,
// PHYSICS.md §4): the conductance of the correlation, the exact exponential update against the
// closed form, the heat the spheres take against the heat the gas loses, and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "hotbed/energy/heat_coupling.h"

#ifdef _OPENMP
#include <omp.h>
#endif

#include "hotbed/core/constants.h"
#include "hotbed/coupling/drag_coupling.h"
#include "hotbed/coupling/voidage_deposition.h"
#include "hotbed/energy/nusselt.h"
#include "hotbed/energy/particle_heating.h"

using namespace hotbed;
using namespace hotbed::energy;

namespace {

// Table 2 gas with the ideal-gas density of air at 110 °C (PHYSICS.md §1).
constexpr double kRho = 0.9213;  // [kg/m³]
constexpr double kMu = 1.85e-5;  // [Pa s]
constexpr double kK = 0.029;     // [W/(m K)]
constexpr double kCp = 1800.0;   // [J/(kg K)]
constexpr double kFloor = 0.3;

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

HeatCoupling coupling_of(const gas::GasGrid& g,
                         params::NusseltModel model = params::NusseltModel::kRanzMarshall) {
  return HeatCoupling(g, kRho, kMu, kK, kCp, model, kFloor, {2010.0, 1500.0});
}

// 3000 spheres of 1 and 0.8 mm, two materials, in the lower 4 cm, moving; T 360–375 K.
particles::ParticleStore random_bed(std::uint64_t seed, int n) {
  const gas::GasGrid g;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, g.width), uz(0.0, 0.04), uv(-0.3, 0.3),
      ut(360.0, 375.0);
  particles::ParticleStore p;
  for (int i = 0; i < n; ++i) {
    const double r = (i % 2 == 0) ? 5e-4 : 4e-4;
    p.add(Vec3(ux(rng), 5e-4, uz(rng)), Vec3(uv(rng), 0.1 * uv(rng), uv(rng)), Vec3::Zero(), r,
          920.0, ut(rng), i % 3 == 0 ? 1 : 0);
  }
  return p;
}

// Gas rising at 0.75 m/s superficial through the deposited bed, T from 376 K at the bottom to
// 390 K at the top (hotter than every sphere).
gas::GasField bed_gas(const gas::GasGrid& g, const particles::ParticleStore& p) {
  gas::GasField f(g, 101325.0, 383.15);
  coupling::deposit_voidage(g, p, f.voidage);
  f.voidage_old = f.voidage;
  for (int k = 0; k <= g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i) {
      const double eps = std::max(f.voidage[g.cell(i, 0, std::min(k, g.nz - 1))], kFloor);
      f.w[g.z_face(i, 0, k)] = 0.75 / eps;
    }
  }
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i)
      f.temperature[g.cell(i, 0, k)] = 376.0 + 14.0 * g.cell_z(k) / g.height + 0.1 * i;
  }
  return f;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The kernel.

TEST(ParticleHeating, ExactUpdateMatchesTheClosedForm) {
  // A 1 mm PE sphere: m = 4.8171e-7 kg, m c_p = 9.6824e-4 J/K; G = 5.3204e-4 W/K, τ = 1.8198 s.
  const double m = 920.0 * 4.0 / 3.0 * kPi * 1.25e-10;
  const double capacity = m * 2010.0, g = 5.320446179555353e-4;
  const double t0 = 368.15, tg = 383.15;
  EXPECT_NEAR(heating_time_constant(g, capacity), 1.8198452219232730, 1e-12);
  for (const double dt : {5e-7, 1e-3, 0.1}) {
    const int n = dt < 1e-6 ? 20000 : 30;
    double t = t0, heat = 0.0;
    for (int s = 0; s < n; ++s) {
      const LumpedHeating h = lumped_heating_step(t, tg, g, capacity, dt);
      t = h.temperature;
      heat += h.heat;
    }
    const double exact = tg + (t0 - tg) * std::exp(-n * dt * g / capacity);
    // Round-off: n additions to a 383 K value (ulp 5.7e-14 K).
    EXPECT_NEAR(t, exact, 1e-13 * n + 1e-12) << "dt " << dt;
    EXPECT_NEAR(heat, capacity * (t - t0), 1e-12 * capacity * (t - t0)) << "dt " << dt;
    EXPECT_GT(heat, 0.0);
  }
  // Unconditionally stable: a step of 100 τ lands on T_g, never beyond it.
  const LumpedHeating big = lumped_heating_step(t0, tg, g, capacity, 180.0);
  EXPECT_NEAR(big.temperature, tg, 1e-12);
  EXPECT_LE(big.temperature, tg);
  // A sphere hotter than the gas gives heat back (Q < 0).
  EXPECT_LT(lumped_heating_step(390.0, tg, g, capacity, 1e-3).heat, 0.0);
  // No conductance or no heat capacity: no exchange.
  EXPECT_EQ(lumped_heating_step(t0, tg, 0.0, capacity, 1.0).temperature, t0);
  EXPECT_EQ(lumped_heating_step(t0, tg, g, 0.0, 1.0).temperature, t0);
  EXPECT_EQ(lumped_heating_step(t0, tg, g, 0.0, 1.0).heat, 0.0);
}

// ---------------------------------------------------------------------------------------------
// The coupling.

TEST(HeatCoupling, FreezeEvaluatesTheCorrelationAtTheSphere) {
  const gas::GasGrid g;
  particles::ParticleStore p;
  p.add(Vec3(0.0311, 5e-4, 0.1012), Vec3(0.1, 0.2, 0.3), Vec3::Zero(), 5e-4, 920.0, 368.15, 0);
  gas::GasField f(g, 101325.0, 383.15);
  std::fill(f.voidage.begin(), f.voidage.end(), 0.5);
  std::fill(f.w.begin(), f.w.end(), 1.5);
  // T linear in x and z: CIC interpolation is exact for it.
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i)
      f.temperature[g.cell(i, 0, k)] = 380.0 + 100.0 * g.cell_x(i) + 20.0 * g.cell_z(k);
  }
  coupling::DragCoupling drag(g, kRho, kMu, params::DragModel::kGidaspow, kFloor);
  drag.freeze(f, p);  // U at the sphere: (0, 0, 1.5)
  p.heat_sum[0] = 7.0;
  for (const auto model : {params::NusseltModel::kRanzMarshall, params::NusseltModel::kGunn}) {
    const HeatCoupling c = coupling_of(g, model);
    ASSERT_TRUE(c.compatible(f, p));
    c.freeze(f, p);
    // slip = |(−0.1, −0.2, 1.2)| = 1.2206556, Re = 0.9213 · 1e-3 · 0.5 · 1.2206556/1.85e-5
    const double slip = std::sqrt(0.01 + 0.04 + 1.44);
    const double re = kRho * 1e-3 * 0.5 * slip / kMu;
    const double pr = kCp * kMu / kK;
    const double nu = model == params::NusseltModel::kRanzMarshall
                          ? 2.0 + 0.6 * std::sqrt(re) * std::cbrt(pr)
                          : (7.0 - 5.0 + 1.25) * (1.0 + 0.7 * std::pow(re, 0.2) * std::cbrt(pr)) +
                                (1.33 - 1.2 + 0.3) * std::pow(re, 0.7) * std::cbrt(pr);
    EXPECT_NEAR(rel(p.heat_coefficient[0], nu * kK / 1e-3 * kPi * 1e-6), 0.0, 1e-13);
    EXPECT_NEAR(p.gas_temperature[0], 380.0 + 100.0 * 0.0311 + 20.0 * 0.1012, 1e-11);
    EXPECT_EQ(p.heat_sum[0], 0.0) << "a new CFD step starts a new sum";
  }
  // The voidage seen is clamped to [floor, 1], as the drag's.
  const HeatCoupling gunn = coupling_of(g, params::NusseltModel::kGunn);
  std::fill(f.voidage.begin(), f.voidage.end(), 0.1);
  gunn.freeze(f, p);
  const double at_floor = p.heat_coefficient[0];
  std::fill(f.voidage.begin(), f.voidage.end(), kFloor);
  gunn.freeze(f, p);
  EXPECT_EQ(p.heat_coefficient[0], at_floor);
  std::fill(f.voidage.begin(), f.voidage.end(), 1.2);
  gunn.freeze(f, p);
  const double above_one = p.heat_coefficient[0];
  std::fill(f.voidage.begin(), f.voidage.end(), 1.0);
  gunn.freeze(f, p);
  EXPECT_EQ(p.heat_coefficient[0], above_one);
}

TEST(HeatCoupling, SubStepsFollowTheExactExponential) {
  const gas::GasGrid g;
  particles::ParticleStore p;
  p.add(Vec3(0.03, 5e-4, 0.1), Vec3::Zero(), Vec3::Zero(), 5e-4, 920.0, 368.15, 0);
  p.add(Vec3(0.02, 5e-4, 0.05), Vec3::Zero(), Vec3::Zero(), 4e-4, 920.0, 390.0, 1);
  gas::GasField f(g, 101325.0, 383.15);
  std::fill(f.w.begin(), f.w.end(), 0.75);
  coupling::DragCoupling drag(g, kRho, kMu, params::DragModel::kGidaspow, kFloor);
  const HeatCoupling c = coupling_of(g);
  drag.freeze(f, p);
  c.freeze(f, p);
  const double dt = 5e-7;
  const int n = 200;  // one CFD step of the paper
  for (int s = 0; s < n; ++s) c.add_heat(p, dt);
  const double cp[2] = {2010.0, 1500.0}, t0[2] = {368.15, 390.0};
  for (int i = 0; i < 2; ++i) {
    const double capacity = p.mass[i] * cp[i];
    const double exact =
        383.15 + (t0[i] - 383.15) * std::exp(-n * dt * p.heat_coefficient[i] / capacity);
    EXPECT_NEAR(p.temperature[i], exact, 1e-11) << i;
    EXPECT_NEAR(rel(p.heat_sum[i], capacity * (p.temperature[i] - t0[i])), 0.0, 1e-9) << i;
  }
  EXPECT_GT(p.heat_sum[0], 0.0) << "the cold sphere takes heat";
  EXPECT_LT(p.heat_sum[1], 0.0) << "the hot one gives heat back";
  EXPECT_EQ(c.total_heat(p), p.heat_sum[0] + p.heat_sum[1]);
}

TEST(HeatCoupling, HeatTakenEqualsTheUptakeTheGasLoses) {
  const gas::GasGrid g;
  particles::ParticleStore p = random_bed(11, 3000);
  const gas::GasField f = bed_gas(g, p);
  coupling::DragCoupling drag(g, kRho, kMu, params::DragModel::kGidaspow, kFloor);
  const HeatCoupling c = coupling_of(g, params::NusseltModel::kGunn);
  ASSERT_TRUE(c.compatible(f, p));
  drag.freeze(f, p);
  c.freeze(f, p);
  const double dt = 5e-7;
  for (int s = 0; s < 200; ++s) {
    c.add_heat(p, dt);
    for (std::size_t i = 0; i < p.size(); ++i) p.position[i] += dt * p.velocity[i];  // move
  }
  const double interval = 200 * dt;
  const std::vector<double> uptake = c.heat_uptake(p, interval);
  ASSERT_EQ(uptake.size(), g.cells());
  double gas_loses = 0.0, particles_take = 0.0;
  for (double s : uptake) gas_loses += s * g.cell_volume() * interval;
  for (double q : p.heat_sum) {
    particles_take += q;
    ASSERT_GT(q, 0.0) << "the gas is hotter than every sphere";
  }
  std::printf("heat to 3000 spheres in one CFD step: %.6e J, gas loses %.6e J (rel %.1e)\n",
              particles_take, gas_loses, rel(gas_loses, particles_take));
  EXPECT_NEAR(rel(gas_loses, particles_take), 0.0, 1e-12);
  EXPECT_EQ(c.total_heat(p), particles_take);
  // The cells above the bed (z > 4 cm + a cell) lose nothing.
  for (int k = 15; k < g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i) EXPECT_EQ(uptake[g.cell(i, 0, k)], 0.0);
  }
  EXPECT_EQ(c.heat_uptake(p, 0.0), std::vector<double>(g.cells(), 0.0));
}

TEST(HeatCoupling, ResultsDoNotDependOnTheThreadCount) {
#ifdef _OPENMP
  const gas::GasGrid g;
  particles::ParticleStore p1 = random_bed(29, 3000);
  particles::ParticleStore p2 = p1;
  const gas::GasField f = bed_gas(g, p1);
  coupling::DragCoupling drag(g, kRho, kMu, params::DragModel::kGidaspow, kFloor);
  const HeatCoupling c = coupling_of(g, params::NusseltModel::kGunn);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  drag.freeze(f, p1);
  c.freeze(f, p1);
  for (int s = 0; s < 10; ++s) c.add_heat(p1, 5e-7);
  omp_set_num_threads(std::max(2, threads));
  drag.freeze(f, p2);
  c.freeze(f, p2);
  for (int s = 0; s < 10; ++s) c.add_heat(p2, 5e-7);
  omp_set_num_threads(threads);
  EXPECT_EQ(p1.heat_coefficient, p2.heat_coefficient);
  EXPECT_EQ(p1.gas_temperature, p2.gas_temperature);
  EXPECT_EQ(p1.temperature, p2.temperature);
  EXPECT_EQ(p1.heat_sum, p2.heat_sum);
  EXPECT_EQ(c.heat_uptake(p1, 5e-6), c.heat_uptake(p2, 5e-6));
#else
  GTEST_SKIP() << "built without OpenMP";
#endif
}

TEST(HeatCoupling, CompatibilityChecksGridAndMaterials) {
  const gas::GasGrid g;
  particles::ParticleStore p = random_bed(5, 10);
  const HeatCoupling c = coupling_of(g);
  gas::GasField f(g, 101325.0, 383.15);
  EXPECT_TRUE(c.compatible(f, p));
  gas::GasGrid other = g;
  other.nz = 40;
  EXPECT_FALSE(c.compatible(gas::GasField(other, 101325.0, 383.15), p));
  f.temperature.clear();
  EXPECT_FALSE(c.compatible(f, p));
  f.temperature.assign(g.cells(), 383.15);
  p.material[3] = 2;  // only materials 0 and 1 have a heat capacity
  EXPECT_FALSE(c.compatible(f, p));
  // Such a sphere exchanges no heat (and reads nothing out of range).
  c.freeze(f, p);
  const double t3 = p.temperature[3];
  c.add_heat(p, 1e-3);
  EXPECT_EQ(p.heat_coefficient[3], 0.0);
  EXPECT_EQ(p.temperature[3], t3);
  EXPECT_EQ(p.heat_sum[3], 0.0);
}

// The sub-step decay is kept from the first sub-step after a freeze: a freeze with new
// conductances (the gas changed), a reordering of the spheres and a new step size must each
// be followed, exactly as if the decay were evaluated at every sub-step.
TEST(HeatCoupling, KeptDecayFollowsEachFreezeReorderingAndStep) {
  const gas::GasGrid g;
  particles::ParticleStore p = random_bed(7, 600);
  gas::GasField f = bed_gas(g, p);
  coupling::DragCoupling drag(g, kRho, kMu, params::DragModel::kGidaspow, kFloor);
  const HeatCoupling c = coupling_of(g);
  const double cp[2] = {2010.0, 1500.0};
  // The reference: lumped_heating_step per sphere and sub-step from what the store holds.
  const auto expected_after = [&](const particles::ParticleStore& before, double dt) {
    std::vector<double> t(before.size());
    for (std::size_t i = 0; i < before.size(); ++i)
      t[i] = lumped_heating_step(before.temperature[i], before.gas_temperature[i],
                                 before.heat_coefficient[i],
                                 before.mass[i] * cp[before.material[i]], dt)
                 .temperature;
    return t;
  };
  const auto check = [&](double dt, const char* when) {
    const std::vector<double> expected = expected_after(p, dt);
    c.add_heat(p, dt);
    for (std::size_t i = 0; i < p.size(); ++i)
      ASSERT_EQ(p.temperature[i], expected[i]) << when << ", sphere " << i;
  };
  drag.freeze(f, p);
  c.freeze(f, p);
  check(5e-7, "first sub-step");
  check(5e-7, "second sub-step");
  for (double& w : f.w) w *= 2.0;  // faster gas: larger conductances
  drag.freeze(f, p);
  c.freeze(f, p);
  check(5e-7, "after the second freeze");
  std::vector<std::int32_t> reversed(p.size());
  for (std::size_t k = 0; k < p.size(); ++k)
    reversed[k] = static_cast<std::int32_t>(p.size() - 1 - k);
  p.permute(reversed);
  check(5e-7, "after a reordering");
  check(1e-6, "with a new step");
}
