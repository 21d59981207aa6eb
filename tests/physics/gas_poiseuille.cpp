// PHYSICS.md §9 item 7: plane Poiseuille flow of the gas alone (ε = 1, no gravity, no
// particles). A uniform inlet at U between no-slip side walls develops into
//   w(x) = 6 U x (W − x)/W²,   −dp/dz = 12 μ U/W²,
// which the solver must reproduce within 1 % (max-norm of the profile error relative to the
// centreline value 1.5 U, and the pressure gradient). The discretisation error is second order:
// for the wall ghost-cell treatment the discrete developed solution is exactly
// w_i = A (x_i (W − x_i) + dx²/4) with A = 6U/(W² + 2 dx²), i.e. −0.35 % in the pressure
// gradient and 0.2 % in the profile at 24 cells across, so 1 % leaves margin for the rest
// (entry and outlet effects, the steady-state criterion) while a missing factor fails.
//
// A narrow, viscous test fluid (W = 1 cm, ν = 0.01 m²/s, U = 1 m/s, Re = U W/ν = 1) is
// developed within about one width of the inlet and reaches steady state in ~10³ steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "hotbed/gas/gas_solver.h"

using namespace hotbed;
using namespace hotbed::gas;

TEST(GasPoiseuille, DevelopedProfileAndPressureGradient) {
  GasGrid grid;
  grid.nx = 24;
  grid.nz = 48;
  grid.width = 0.01;      // W [m]
  grid.height = 0.08;     // 8 W
  grid.thickness = 1e-3;  // [m], irrelevant: no friction from the front and back plates
  const GasProperties fluid{1.0, 0.01, 0.03, 1000.0};  // ρ [kg/m³], μ [Pa s]
  const double u_in = 1.0;                             // U [m/s]
  GasSolverSettings s;
  s.inlet_superficial_velocity = u_in;
  s.outlet_pressure = 101325.0;
  s.gravity = Vec3::Zero();
  s.side_walls = params::SideWallCondition::kNoSlip;
  GasSolver solver(grid, fluid, s);
  GasField f = solver.initial_field();

  const double nu = fluid.viscosity / fluid.density;
  const double dx = grid.dx(), dz = grid.dz();
  const double dt = 0.4 / (nu * (1.0 / (dx * dx) + 1.0 / (dz * dz)));  // diffusion number 0.4
  ASSERT_LE(step_limits(f, fluid, dt).diffusion, 0.5);

  const auto start = std::chrono::steady_clock::now();
  const MomentumExchange none;
  int steps = 0;
  double change = 1.0;
  std::vector<double> w_old;
  while (steps < 20000 && change > 1e-11 * u_in) {
    w_old = f.w;
    ASSERT_TRUE(solver.step(f, none, dt).ok());
    ++steps;
    change = 0.0;
    for (std::size_t j = 0; j < f.w.size(); ++j) {
      change = std::max(change, std::abs(f.w[j] - w_old[j]));
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_LE(change, 1e-11 * u_in) << "steady state after " << steps << " steps";

  const double w_width = grid.width;
  const double centre = 1.5 * u_in;
  // The profile on the z-face row at z = 5 W (entry length at Re = 1 is about 0.7 W).
  const int k_row = 30;
  double profile_error = 0.0;
  for (int i = 0; i < grid.nx; ++i) {
    const double x = grid.cell_x(i);
    const double exact = 6.0 * u_in * x * (w_width - x) / (w_width * w_width);
    profile_error = std::max(profile_error, std::abs(f.w[grid.z_face(i, 0, k_row)] - exact));
  }
  profile_error /= centre;
  // The pressure gradient between the cell rows at z ≈ 3 W and 6 W, mean over the width.
  const int k1 = 18, k2 = 36;
  double dpdz = 0.0;
  for (int i = 0; i < grid.nx; ++i) {
    dpdz += (f.pressure[grid.cell(i, 0, k2)] - f.pressure[grid.cell(i, 0, k1)]) / ((k2 - k1) * dz);
  }
  dpdz /= grid.nx;
  const double exact_gradient = 12.0 * fluid.viscosity * u_in / (w_width * w_width);
  const double gradient_error = std::abs(-dpdz - exact_gradient) / exact_gradient;
  double u_max = 0.0;
  for (int k = 10; k < grid.nz; ++k) {
    for (int i = 0; i <= grid.nx; ++i) u_max = std::max(u_max, std::abs(f.u[grid.x_face(i, 0, k)]));
  }

  RecordProperty("steps", steps);
  std::printf("Poiseuille: %d steps in %.3f s; profile error %.3e, gradient error %.3e\n", steps,
              seconds, profile_error, gradient_error);
  EXPECT_LT(profile_error, 0.01);
  EXPECT_LT(gradient_error, 0.01);
  EXPECT_LT(u_max, 1e-3 * u_in) << "no cross flow once developed";
}
