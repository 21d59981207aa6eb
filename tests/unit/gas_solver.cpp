// The gas solver against closed forms (PHYSICS.md §3): hydrostatics, uniform flow, per-cell mass
// conservation with a voidage that changes in time, the pressure drop of a drag block, and the
// time-step checks. The steady states here are exact solutions of the discrete equations, so the
// tolerances are round-off (a wrong sign or factor moves the results by far more).
#include "hotbed/gas/gas_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "hotbed/core/constants.h"
#include "hotbed/gas/gas_pressure_drop.h"
#include "hotbed/gas/gas_step_limits.h"
#include "hotbed/params/field_checks.h"

using namespace hotbed;
using namespace hotbed::gas;

namespace {

constexpr double kDt = 1e-4;  // [s], the paper's CFD step

GasProperties air() { return {0.9213, 1.85e-5, 0.029, 1800.0}; }

GasSolverSettings settings(double u_in, params::SideWallCondition walls) {
  GasSolverSettings s;
  s.inlet_superficial_velocity = u_in;
  s.outlet_pressure = 101325.0;
  s.gravity = Vec3(0.0, 0.0, -9.81);
  s.side_walls = walls;
  s.voidage_floor = 0.3;
  return s;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Σ_f ε_f u·n A_f + (εⁿ⁺¹ − εⁿ) V_c/Δt per cell [m³/s], written out independently of the solver:
// ε clamped at the floor, face ε the mean of the two cells (the one cell at inlet and outlet).
std::vector<double> continuity_residual(const GasField& f, double dt, double floor) {
  const GasGrid& g = f.grid;
  auto eps = [&](int i, int k) { return std::max(f.voidage[g.cell(i, 0, k)], floor); };
  auto eps_old = [&](int i, int k) { return std::max(f.voidage_old[g.cell(i, 0, k)], floor); };
  auto eps_x = [&](int i, int k) {
    return 0.5 * (eps(std::max(i - 1, 0), k) + eps(std::min(i, g.nx - 1), k));
  };
  auto eps_z = [&](int i, int k) {
    return 0.5 * (eps(i, std::max(k - 1, 0)) + eps(i, std::min(k, g.nz - 1)));
  };
  const double ax = g.dz() * g.thickness, az = g.dx() * g.thickness;
  std::vector<double> r(g.cells());
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i) {
      r[g.cell(i, 0, k)] =
          (eps_x(i + 1, k) * f.u[g.x_face(i + 1, 0, k)] - eps_x(i, k) * f.u[g.x_face(i, 0, k)]) *
              ax +
          (eps_z(i, k + 1) * f.w[g.z_face(i, 0, k + 1)] - eps_z(i, k) * f.w[g.z_face(i, 0, k)]) *
              az +
          (eps(i, k) - eps_old(i, k)) * g.cell_volume() / dt;
    }
  }
  return r;
}

}  // namespace

TEST(GasSolver, StartsFromRestIntoHydrostatics) {
  const GasGrid grid;
  const GasSolverSettings s = settings(0.0, params::SideWallCondition::kNoSlip);
  GasSolver solver(grid, air(), s);
  GasField f(grid, s.outlet_pressure, 368.15);  // uniform pressure: not in equilibrium
  const MomentumExchange none;
  for (int n = 0; n < 100; ++n) ASSERT_TRUE(solver.step(f, none, kDt).ok());
  const double rho_g = air().density * 9.81;
  for (int k = 0; k < grid.nz; ++k) {
    for (int i = 0; i < grid.nx; ++i) {
      EXPECT_NEAR(f.pressure[grid.cell(i, 0, k)],
                  s.outlet_pressure + rho_g * (grid.height - grid.cell_z(k)), 1e-8);
    }
  }
  EXPECT_LT(max_abs(f.u), 1e-12);
  EXPECT_LT(max_abs(f.w), 1e-12);
  EXPECT_NEAR(inlet_pressure(f), s.outlet_pressure + rho_g * grid.height, 1e-8);
  EXPECT_NEAR(solver.pressure_drop(f), 0.0, 1e-8);
}

TEST(GasSolver, InitialFieldIsAtRestInHydrostatics) {
  const GasGrid grid;
  GasSolver solver(grid, air(), settings(0.0, params::SideWallCondition::kNoSlip));
  GasField f = solver.initial_field();
  const std::vector<double> p0 = f.pressure;
  for (int n = 0; n < 10; ++n) ASSERT_TRUE(solver.step(f, MomentumExchange{}, kDt).ok());
  for (std::size_t c = 0; c < p0.size(); ++c) EXPECT_NEAR(f.pressure[c], p0[c], 1e-8);
  EXPECT_LT(max_abs(f.w), 1e-12);
}

TEST(GasSolver, UniformFlowStaysUniformBetweenFreeSlipWalls) {
  const GasGrid grid;
  const double u_in = 0.75;
  GasSolver solver(grid, air(), settings(u_in, params::SideWallCondition::kFreeSlip));
  GasField f = solver.initial_field();
  const MomentumExchange none(grid.cells());
  for (int n = 0; n < 200; ++n) ASSERT_TRUE(solver.step(f, none, kDt).ok());
  for (double w : f.w) EXPECT_NEAR(w, u_in, 1e-12);
  EXPECT_LT(max_abs(f.u), 1e-12);
  // The gas head alone: ΔP net of it vanishes.
  EXPECT_NEAR(solver.pressure_drop(f), 0.0, 1e-8);
}

TEST(GasSolver, NoSlipWallsSlowTheGasNextToThem) {
  const GasGrid grid;
  const double u_in = 0.75;
  GasSolver solver(grid, air(), settings(u_in, params::SideWallCondition::kNoSlip));
  GasField f = solver.initial_field();
  for (int n = 0; n < 200; ++n) ASSERT_TRUE(solver.step(f, MomentumExchange{}, kDt).ok());
  const int k = grid.nz / 2;
  const double wall = f.w[grid.z_face(0, 0, k)], centre = f.w[grid.z_face(grid.nx / 2, 0, k)];
  EXPECT_LT(wall, u_in);
  EXPECT_GT(centre, u_in);
  EXPECT_NEAR(wall, f.w[grid.z_face(grid.nx - 1, 0, k)], 1e-12 * u_in) << "mirror symmetry";
}

TEST(GasSolver, ConservesMassCellByCellWhileTheVoidageChanges) {
  const GasGrid grid;
  const double u_in = 0.75, floor = 0.3;
  GasSolver solver(grid, air(), settings(u_in, params::SideWallCondition::kNoSlip));
  // ε(x, z, t) dips below the floor in places (the clamp must be consistent) and moves ~1e-2
  // per step, so (εⁿ⁺¹ − εⁿ) V/Δt is comparable to the inlet flux through a cell.
  auto voidage = [&](int i, int k, int n) {
    const double x = grid.cell_x(i) / grid.width, z = grid.cell_z(k) / grid.height;
    return 0.6 + 0.3 * std::sin(2.0 * kPi * x) * std::cos(3.0 * kPi * z) +
           0.08 * std::sin(0.15 * n + 5.0 * x + 7.0 * z);
  };
  GasField f = solver.initial_field();
  MomentumExchange m(grid.cells());
  auto deposit = [&](int n) {
    for (int k = 0; k < grid.nz; ++k) {
      for (int i = 0; i < grid.nx; ++i) {
        const std::size_t c = grid.cell(i, 0, k);
        f.voidage_old[c] = f.voidage[c];
        f.voidage[c] = voidage(i, k, n);
        const double solid = 1.0 - std::max(f.voidage[c], floor);
        m.coefficient[c] = 2e5 * solid * solid;  // [kg/(m³ s)], Ergun-like
        m.particle_momentum_x[c] = m.coefficient[c] * 0.01;
        m.particle_momentum_z[c] = m.coefficient[c] * -0.02;
      }
    }
  };
  deposit(0);
  deposit(0);  // εⁿ = εⁿ⁺¹ for the start
  const double inlet_per_cell = u_in * grid.dx() * grid.thickness;  // [m³/s]
  for (int n = 1; n <= 30; ++n) {
    deposit(n);
    ASSERT_TRUE(solver.step(f, m, kDt).ok());
    double change = 0.0;
    for (std::size_t c = 0; c < grid.cells(); ++c) {
      change = std::max(
          change, std::abs(std::max(f.voidage[c], floor) - std::max(f.voidage_old[c], floor)));
    }
    const double scale = inlet_per_cell + change * grid.cell_volume() / kDt;
    ASSERT_GT(change * grid.cell_volume() / kDt, 0.3 * inlet_per_cell) << "a real test";
    EXPECT_LT(max_abs(continuity_residual(f, kDt, floor)) / scale, 1e-10) << "step " << n;
  }
  EXPECT_LT(max_abs(f.w), 50.0) << "stays bounded";
}

// ε uniform, K uniform in the lower half, V̄_z given: the steady flow is w = U/ε everywhere and
//   dp/dz = −K (U/ε − V̄) + ε ρ g_z, so ΔP = K (U/ε − V̄) h − (1 − ε) ρ |g| H net of ρ |g| H.
// The discrete steady state is exact (face K the mean of the cells, linear extrapolation to
// z = 0), so a missing ε, a superficial instead of interstitial velocity or a wrong sign of V̄
// or of ε ρ g breaks it by far more than round-off.
TEST(GasSolver, PressureDropOfADragBlockIsTheDragIntegral) {
  GasGrid grid;
  grid.nx = 4;
  grid.nz = 40;
  const GasProperties gas{1.2, 1.85e-5, 0.029, 1000.0};
  const double u_in = 0.5, eps = 0.5, k_drag = 2000.0;
  const int block = 20;  // cells
  const double h = block * grid.dz();
  for (double v_bar : {0.0, 0.3}) {
    GasSolver solver(grid, gas, settings(u_in, params::SideWallCondition::kFreeSlip));
    GasField f = solver.initial_field();
    std::fill(f.voidage.begin(), f.voidage.end(), eps);
    std::fill(f.voidage_old.begin(), f.voidage_old.end(), eps);
    MomentumExchange m(grid.cells());
    for (int k = 0; k < block; ++k) {
      for (int i = 0; i < grid.nx; ++i) {
        m.coefficient[grid.cell(i, 0, k)] = k_drag;
        m.particle_momentum_z[grid.cell(i, 0, k)] = k_drag * v_bar;
      }
    }
    for (int n = 0; n < 20; ++n) ASSERT_TRUE(solver.step(f, m, kDt).ok());
    for (double w : f.w) EXPECT_NEAR(w, u_in / eps, 1e-12);
    const double expected =
        k_drag * (u_in / eps - v_bar) * h - (1.0 - eps) * gas.density * 9.81 * grid.height;
    EXPECT_NEAR(solver.pressure_drop(f), expected, 1e-9 * std::abs(expected)) << "V̄ " << v_bar;
  }
}

TEST(GasSolver, ConstructsFromTheCase) {
  params::CaseParams p;
  p.gas.cells_x = 10;
  p.gas.cells_z = 40;
  GasSolver solver(p);
  EXPECT_EQ(solver.grid().nx, 10);
  EXPECT_DOUBLE_EQ(solver.grid().height, p.geometry.height);
  EXPECT_NEAR(solver.properties().density, 0.9213, 1e-4);
  const GasField f = solver.initial_field();
  EXPECT_NEAR(inlet_pressure(f), 101325.0 + solver.properties().density * 9.81 * 0.24, 1e-8);
  EXPECT_DOUBLE_EQ(f.w[0], 0.75);
  p.gravity.enabled = false;
  EXPECT_EQ(GasSolver(p).settings().gravity.z(), 0.0);
}

TEST(GasSolver, RejectsAFieldOfAnotherGridAndABadStep) {
  GasSolver solver(GasGrid{}, air(), settings(0.75, params::SideWallCondition::kNoSlip));
  GasGrid other;
  other.nx = 10;
  GasField wrong(other, 101325.0, 368.15);
  EXPECT_FALSE(solver.step(wrong, MomentumExchange{}, kDt).ok());
  GasField f = solver.initial_field();
  const GasField before = f;
  EXPECT_FALSE(solver.step(f, MomentumExchange{}, 0.0).ok());
  EXPECT_FALSE(solver.step(f, MomentumExchange(7), kDt).ok());
  EXPECT_EQ(f.w, before.w);
  EXPECT_EQ(f.pressure, before.pressure);
}

TEST(GasStepLimits, CflAndDiffusionNumbers) {
  const GasGrid grid;
  GasSolver solver(grid, air(), settings(0.75, params::SideWallCondition::kNoSlip));
  const StepLimits s = step_limits(solver.initial_field(), air(), kDt);
  EXPECT_NEAR(s.cfl, 0.75 * kDt / grid.dz(), 1e-15);
  const double nu = 1.85e-5 / 0.9213;
  EXPECT_NEAR(s.diffusion, nu * kDt * 2.0 / (grid.dx() * grid.dx()), 1e-15);
}

TEST(GasStepLimits, PaperCasePasses) { EXPECT_TRUE(check_time_step(params::CaseParams{}).ok()); }

TEST(GasStepLimits, NamesTheFieldValueAndLimitOfACflBreach) {
  params::CaseParams p;
  p.numerics.cfd_time_step = 2e-3;
  const Status s = check_time_step(p);
  ASSERT_FALSE(s.ok());
  ASSERT_EQ(s.error().fields.size(), 1u);
  EXPECT_EQ(s.error().fields[0].field, "numerics.cfd_time_step_s");
  const std::string& msg = s.error().fields[0].message;
  // U/ε_floor = 2.5 m/s through dz = 3 mm: at most 1.2e-3 s.
  EXPECT_NE(msg.find("got 0.002"), std::string::npos) << msg;
  EXPECT_NE(msg.find("at most 0.0012 s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("CFL"), std::string::npos) << msg;
}

TEST(GasStepLimits, NamesTheFieldValueAndLimitOfADiffusionBreach) {
  params::CaseParams p;
  p.gas.viscosity = 1e-2;  // [Pa s], ν = 0.01085 m²/s
  p.numerics.cfd_time_step = 1e-3;
  const Status s = check_time_step(p);
  ASSERT_FALSE(s.ok());
  ASSERT_EQ(s.error().fields.size(), 1u);
  EXPECT_EQ(s.error().fields[0].field, "numerics.cfd_time_step_s");
  const std::string& msg = s.error().fields[0].message;
  const double nu = 1e-2 * kGasConstant * 383.15 / (101325.0 * 0.028965);
  const double limit = 0.5 / (nu * 2.0 / (0.003 * 0.003));
  EXPECT_NE(msg.find("at most " + params::format_approx(limit) + " s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("got 0.001"), std::string::npos) << msg;
  EXPECT_NE(msg.find("diffusion"), std::string::npos) << msg;
  p.gas.enabled = false;
  EXPECT_TRUE(check_time_step(p).ok());
}

TEST(GasPressureDrop, ExtrapolatesALinearPressureToTheDistributorExactly) {
  GasGrid grid;
  grid.nx = 3;
  grid.nz = 5;
  GasField f(grid, 0.0, 300.0);
  for (int k = 0; k < grid.nz; ++k) {
    for (int i = 0; i < grid.nx; ++i)
      f.pressure[grid.cell(i, 0, k)] = 1000.0 - 50.0 * grid.cell_z(k);
  }
  EXPECT_NEAR(inlet_pressure(f), 1000.0, 1e-10);
  const GasProperties gas{2.0, 1e-5, 0.03, 1000.0};
  EXPECT_NEAR(pressure_drop(f, gas, -9.81, 990.0), 10.0 - 2.0 * 9.81 * grid.height, 1e-10);
}
