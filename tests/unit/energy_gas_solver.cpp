// The gas energy equation (gas_energy_solver.h) on velocity fields from real gas steps: the
// face fluxes close the gas solver's continuity, a uniform temperature stays uniform, the
// energy ledger closes every step, a hot inlet front advances from the distributor, and the
// time-step check. Flow fields with a voidage that changes in time make ∂ε/∂t as large as the
// inlet flux, so a flux or storage term inconsistent with the gas solver shows up at O(1)
// instead of round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hotbed/core/constants.h"
#include "hotbed/energy/energy_step_limits.h"
#include "hotbed/energy/gas_energy_solver.h"
#include "hotbed/energy/gas_face_flux.h"
#include "hotbed/gas/gas_solver.h"

using namespace hotbed;
using namespace hotbed::energy;

namespace {

constexpr double kDt = 1e-4;     // [s], the paper's CFD step
constexpr double kUin = 0.75;    // [m/s]
constexpr double kFloor = 0.3;   // [-]
constexpr double kT0 = 368.15;   // [K], bed and gas at gas-on
constexpr double kTin = 383.15;  // [K], hot inlet
constexpr double kRho = 0.9213;  // [kg/m³]
constexpr double kCp = 1800.0;   // [J/(kg K)]
constexpr double kK = 0.029;     // [W/(m K)]

gas::GasProperties air() { return {kRho, 1.85e-5, kK, kCp}; }

gas::GasSolverSettings settings() {
  gas::GasSolverSettings s;
  s.inlet_superficial_velocity = kUin;
  s.voidage_floor = kFloor;
  s.temperature = kT0;
  return s;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// A bed whose ε(x, z, t) dips below the floor in places and moves ~1e-2 per step, with an
// Ergun-like drag, as in tests/unit/gas_solver.cpp.
class MovingBed {
 public:
  explicit MovingBed(const gas::GasGrid& g) : g_(g), m_(g.cells()) {}

  double voidage(int i, int k, int n) const {
    const double x = g_.cell_x(i) / g_.width, z = g_.cell_z(k) / g_.height;
    return 0.6 + 0.3 * std::sin(2.0 * kPi * x) * std::cos(3.0 * kPi * z) +
           0.08 * std::sin(0.15 * n + 5.0 * x + 7.0 * z);
  }

  // voidage_old ← voidage, voidage ← ε of step n, and the drag of that bed.
  void deposit(gas::GasField& f, int n) {
    for (int k = 0; k < g_.nz; ++k) {
      for (int i = 0; i < g_.nx; ++i) {
        const std::size_t c = g_.cell(i, 0, k);
        f.voidage_old[c] = f.voidage[c];
        f.voidage[c] = voidage(i, k, n);
        const double solid = 1.0 - std::max(f.voidage[c], kFloor);
        m_.coefficient[c] = 2e5 * solid * solid;  // [kg/(m³ s)]
        m_.particle_momentum_x[c] = m_.coefficient[c] * 0.01;
        m_.particle_momentum_z[c] = m_.coefficient[c] * -0.02;
      }
    }
  }

  const gas::MomentumExchange& exchange() const { return m_; }

 private:
  gas::GasGrid g_;
  gas::MomentumExchange m_;
};

double max_voidage_change(const gas::GasField& f) {
  double change = 0.0;
  for (std::size_t c = 0; c < f.voidage.size(); ++c) {
    change = std::max(change, std::abs(solver_voidage(f.voidage[c], kFloor) -
                                       solver_voidage(f.voidage_old[c], kFloor)));
  }
  return change;
}

}  // namespace

TEST(GasFaceFlux, ClosesTheGasSolversContinuity) {
  const gas::GasGrid g;
  gas::GasSolver solver(g, air(), settings());
  gas::GasField f = solver.initial_field();
  MovingBed bed(g);
  bed.deposit(f, 0);
  bed.deposit(f, 0);
  const double inlet_per_cell = kUin * g.dx() * g.thickness;  // [m³/s]
  double worst = 0.0;
  FaceFluxes flux;
  for (int n = 1; n <= 30; ++n) {
    bed.deposit(f, n);
    ASSERT_TRUE(solver.step(f, bed.exchange(), kDt).ok());
    const double change = max_voidage_change(f) * g.cell_volume() / kDt;
    ASSERT_GT(change, 0.3 * inlet_per_cell) << "∂ε/∂t comparable to the inlet flux";
    const double r = max_abs(continuity_residual(f, kFloor, kDt)) / (inlet_per_cell + change);
    worst = std::max(worst, r);
    EXPECT_LT(r, 1e-12) << "step " << n;
    gas_face_fluxes(f, kFloor, flux);
    for (int i = 0; i < g.nx; ++i)
      EXPECT_NEAR(flux.z[g.z_face(i, 0, 0)], inlet_per_cell, 1e-15 * inlet_per_cell);
  }
  std::printf("continuity with the energy solver's fluxes: max |residual| / flux = %.2e\n", worst);
}

TEST(GasEnergySolver, UniformTemperatureStaysUniform) {
  const gas::GasGrid g;
  gas::GasSolver solver(g, air(), settings());
  GasEnergySolver energy(g, kRho, kCp, kK, kUin, kT0, kFloor);  // T_in = T of the gas
  gas::GasField f = solver.initial_field();
  MovingBed bed(g);
  bed.deposit(f, 0);
  bed.deposit(f, 0);
  double worst = 0.0;
  for (int n = 1; n <= 50; ++n) {
    bed.deposit(f, n);
    ASSERT_TRUE(solver.step(f, bed.exchange(), kDt).ok());
    ASSERT_TRUE(energy.step(f, {}, kDt).ok());
    for (double t : f.temperature) worst = std::max(worst, std::abs(t - kT0) / kT0);
  }
  std::printf("uniform T: max |T − T0|/T0 = %.2e over 50 steps\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(GasEnergySolver, LedgerClosesEveryStep) {
  const gas::GasGrid g;
  gas::GasSolver solver(g, air(), settings());
  GasEnergySolver energy(g, kRho, kCp, kK, kUin, kTin, kFloor);
  gas::GasField f = solver.initial_field();
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i)
      f.temperature[g.cell(i, 0, k)] = kT0 + 3.0 * std::sin(0.3 * i) * std::cos(0.2 * k);
  }
  MovingBed bed(g);
  bed.deposit(f, 0);
  bed.deposit(f, 0);
  const double v = g.cell_volume();
  const double area = g.dx() * g.thickness;
  std::vector<double> uptake(g.cells());
  EnergyLedger sum;
  double worst_h = 0.0, worst_in = 0.0;
  for (int n = 1; n <= 50; ++n) {
    const double h0 = energy.gas_enthalpy(f);  // ε of the previous step: this step's ε^n
    bed.deposit(f, n);
    // Mostly heating the particles, some cells the other way; up to a fifth of the inlet's
    // heating of the bottom row, ρ cp U (T_in − T0)/dz ≈ 6e6 W/m³.
    double to_particles = 0.0, gross = 0.0;
    for (std::size_t c = 0; c < g.cells(); ++c) {
      uptake[c] =
          1e6 * (1.0 - std::max(f.voidage[c], kFloor)) * (0.5 + std::sin(0.7 * c + 0.1 * n));
      to_particles += uptake[c] * v * kDt;
      gross += std::abs(uptake[c]) * v * kDt;
    }
    ASSERT_TRUE(solver.step(f, bed.exchange(), kDt).ok());
    ASSERT_TRUE(energy.step(f, uptake, kDt).ok());
    const double h1 = energy.gas_enthalpy(f);
    const EnergyLedger& s = energy.last_step();
    EXPECT_NEAR(s.inflow_j, g.nx * kRho * kCp * kUin * area * kTin * kDt, 1e-15 * s.inflow_j);
    EXPECT_NEAR(s.to_particles_j, to_particles, 1e-13 * std::abs(s.inflow_j));
    ASSERT_GT(gross, 0.1 * s.inflow_j) << "a real sink";
    const double closure = std::abs((h1 - h0) - (s.inflow_j - s.outflow_j - s.to_particles_j));
    worst_h = std::max(worst_h, closure / h1);
    worst_in = std::max(worst_in, closure / s.inflow_j);
    EXPECT_LT(closure / h1, 1e-12) << "step " << n;
    sum.inflow_j += s.inflow_j;
    sum.outflow_j += s.outflow_j;
    sum.to_particles_j += s.to_particles_j;
  }
  std::printf(
      "ledger closure: max |ΔH − (in − out − particles)| = %.2e H = %.2e of a step's inflow\n",
      worst_h, worst_in);
  EXPECT_NEAR(energy.ledger().inflow_j, sum.inflow_j, 1e-12 * sum.inflow_j);
  EXPECT_NEAR(energy.ledger().outflow_j, sum.outflow_j, 1e-12 * sum.inflow_j);
  EXPECT_NEAR(energy.ledger().to_particles_j, sum.to_particles_j, 1e-12 * sum.inflow_j);
  energy.set_ledger({});
  EXPECT_EQ(energy.ledger().inflow_j, 0.0);
}

// ε = 0.45 fixed, no particles' heat: the gas alone carries the inlet temperature up at its
// interstitial speed w = U/ε = 1.667 m/s (0.056 cells per step). Explicit upwind and nearest-
// neighbour conduction reach one more row per step, so after n steps rows ≥ n are untouched,
// and by the maximum principle (CFL 0.056, D_T 3.9e-4) T stays within [T0, T_in].
TEST(GasEnergySolver, HotInletFrontAdvancesFromTheDistributor) {
  const gas::GasGrid g;
  gas::GasSolver solver(g, air(), settings());
  GasEnergySolver energy(g, kRho, kCp, kK, kUin, kTin, kFloor);
  gas::GasField f = solver.initial_field();
  const double eps = 0.45;
  std::fill(f.voidage.begin(), f.voidage.end(), eps);
  std::fill(f.voidage_old.begin(), f.voidage_old.end(), eps);
  const gas::MomentumExchange none(g.cells());
  const auto row_mean = [&](int k) {
    double s = 0.0;
    for (int i = 0; i < g.nx; ++i) s += f.temperature[g.cell(i, 0, k)];
    return s / g.nx;
  };
  const double mid = 0.5 * (kT0 + kTin);
  for (int n = 1; n <= 400; ++n) {
    ASSERT_TRUE(solver.step(f, none, kDt).ok());
    ASSERT_TRUE(energy.step(f, {}, kDt).ok());
    for (double t : f.temperature) {
      ASSERT_GE(t, kT0 - 1e-10) << "step " << n;
      ASSERT_LE(t, kTin + 1e-10) << "step " << n;
    }
    for (int k = n; k < std::min(g.nz, n + 5); ++k)
      ASSERT_NEAR(row_mean(k), kT0, 1e-12 * kT0) << "row " << k << " untouched at step " << n;
    if (n == 1) {
      EXPECT_GT(row_mean(0), kT0 + 0.1) << "the bottom row heats first";
    }
    if (n % 100 == 0) {
      for (int k = 1; k < g.nz; ++k) EXPECT_LE(row_mean(k), row_mean(k - 1) + 1e-9);
      // The row where the mean crosses the mid temperature, against the front at w t.
      int k_mid = 0;
      while (k_mid < g.nz && row_mean(k_mid) > mid) ++k_mid;
      const double front = kUin / eps * n * kDt / g.dz();  // [cells]
      std::printf("step %d: front at %.2f cells, mid-temperature row %d\n", n, front, k_mid);
      EXPECT_NEAR(k_mid, front, 1.5);
    }
  }
}

TEST(GasEnergySolver, BuildsFromTheCase) {
  const params::CaseParams p;
  const GasEnergySolver energy(p);
  EXPECT_EQ(energy.grid().nx, p.gas.cells_x);
  EXPECT_EQ(energy.grid().nz, p.gas.cells_z);
  EXPECT_EQ(energy.inlet_temperature(), p.gas.inlet_temperature);
  EXPECT_EQ(energy.inlet_superficial_velocity(), p.gas.inlet_superficial_velocity);
  EXPECT_EQ(energy.voidage_floor(), p.gas.voidage_floor);
  const gas::GasProperties gas = gas::gas_properties(p.gas);
  EXPECT_NEAR(energy.thermal_diffusivity(), gas.conductivity / (gas.density * gas.heat_capacity),
              1e-18);
}

TEST(GasEnergySolver, ErrorsLeaveTheFieldUnchanged) {
  const gas::GasGrid g;
  gas::GasSolver solver(g, air(), settings());
  GasEnergySolver energy(g, kRho, kCp, kK, kUin, kTin, kFloor);
  gas::GasField f = solver.initial_field();
  ASSERT_TRUE(solver.step(f, gas::MomentumExchange{}, kDt).ok());
  const std::vector<double> t0 = f.temperature;
  EXPECT_FALSE(energy.step(f, std::vector<double>(3, 0.0), kDt).ok()) << "uptake size";
  EXPECT_FALSE(energy.step(f, {}, 0.0).ok());
  EXPECT_FALSE(energy.step(f, {}, std::nan("")).ok());
  gas::GasGrid other = g;
  other.nz = 40;
  gas::GasField wrong(other, 101325.0, kT0);
  EXPECT_FALSE(energy.step(wrong, {}, kDt).ok());
  GasEnergySolver slower(g, kRho, kCp, kK, 0.5, kTin, kFloor);
  const Status s = slower.step(f, {}, kDt);
  ASSERT_FALSE(s.ok()) << "a field from another inlet velocity";
  EXPECT_NE(s.error().message.find("inlet"), std::string::npos) << s.error().message;
  std::vector<double> bad(g.cells(), 0.0);
  bad[17] = std::nan("");
  EXPECT_FALSE(energy.step(f, bad, kDt).ok());
  EXPECT_EQ(f.temperature, t0);
  EXPECT_EQ(energy.ledger().inflow_j, 0.0);
  EXPECT_EQ(energy.ledger().to_particles_j, 0.0);
}

TEST(EnergyStepLimits, ThermalDiffusionNamesTheTimeStep) {
  params::CaseParams p;  // paper: D_T = 3.9e-4 at Δt = 1e-4 s, the limit is at 0.129 s
  const gas::GasProperties gas = gas::gas_properties(p.gas);
  const double alpha = gas.conductivity / (gas.density * gas.heat_capacity);
  const double d = thermal_diffusion_number(alpha, p.numerics.cfd_time_step, 3e-3, 3e-3);
  std::printf("paper case: alpha = %.4g m^2/s, D_T = %.3g\n", alpha, d);
  EXPECT_NEAR(d, 3.886e-4, 1e-6);
  EXPECT_TRUE(check_time_step(p).ok());
  p.numerics.cfd_time_step = 0.2;  // D_T = 0.78
  const Status s = check_time_step(p);
  ASSERT_FALSE(s.ok());
  ASSERT_EQ(s.error().fields.size(), 1u);
  EXPECT_EQ(s.error().fields[0].field, "numerics.cfd_time_step_s");
  EXPECT_NE(s.error().fields[0].message.find("got 0.2"), std::string::npos)
      << s.error().fields[0].message;
  EXPECT_NE(s.error().fields[0].message.find("at most 0.129 s"), std::string::npos)
      << s.error().fields[0].message;
  p.energy.enabled = false;
  EXPECT_TRUE(check_time_step(p).ok()) << "no energy equation, no limit";
  p.energy.enabled = true;
  p.gas.enabled = false;
  EXPECT_TRUE(check_time_step(p).ok());
}
