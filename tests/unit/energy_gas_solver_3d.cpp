// The gas solver on grids more than one cell thick (gas/gas_solver.h): the y direction is
// checked against the two it must agree with.
//   - A 3-D grid whose every y-layer is the same, with free-slip front and back plates, is the
//     grid one cell thick repeated: u, w and p per layer equal the one-cell-thick solution and
//     v stays 0 (to the conjugate-gradient tolerance).
//   - Exchanging x and y (width ↔ thickness, the drag field and the wall conditions with them)
//     exchanges u and v: a y term with a wrong index, sign or spacing breaks the mirror.
//   - Continuity holds per cell after steps with a voidage that varies in x, y and z.
//   - The gas energy on such a grid: a uniform temperature stays uniform, and the enthalpy
//     ledger closes every step to round-off, as one cell thick.
//   - A jet through part of the distributor blows through its own faces only and keeps both.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "hotbed/energy/gas_energy_solver.h"
#include "hotbed/energy/gas_face_flux.h"
#include "hotbed/gas/gas_solver.h"
#include "hotbed/gas/inlet_jet.h"

using namespace hotbed;
using namespace hotbed::gas;

namespace {

constexpr double kDt = 1e-4;  // [s]

GasProperties air() { return GasProperties{1.2, 1.8e-5, 0.026, 1005.0}; }

GasSolverSettings settings(params::SideWallCondition side, params::SideWallCondition plates) {
  GasSolverSettings s;
  s.inlet_superficial_velocity = 0.5;
  s.outlet_pressure = 101325.0;
  s.gravity = Vec3(0.0, 0.0, -9.81);
  s.side_walls = side;
  s.front_back_walls = plates;
  s.voidage_floor = 0.3;
  return s;
}

// A packed region (ε = 0.45, K = 2e4 kg/(m³ s), particles moving up at 0.02 m/s) in the lower
// half of the bed: over the first half of x, and through the whole thickness or (`corner`)
// only its first third. `turned` exchanges the roles of x and y.
void packed_region(const GasGrid& g, bool corner, bool turned, GasField& f, MomentumExchange& m) {
  m = MomentumExchange(g.cells());
  for (int k = 0; k < g.nz / 2; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int a = turned ? j : i, b = turned ? i : j;
        const int na = turned ? g.ny : g.nx, nb = turned ? g.nx : g.ny;
        if (a >= na / 2 || (corner && b >= nb / 3)) continue;
        const std::size_t c = g.cell(i, j, k);
        f.voidage[c] = 0.45;
        m.coefficient[c] = 2e4;
        m.particle_momentum_z[c] = 2e4 * 0.02;
      }
  f.voidage_old = f.voidage;
}

// voidage_old ← voidage, voidage ← a bed that varies in x, y, z and with step n [-].
void move_bed(const GasGrid& g, GasField& f, int n) {
  f.voidage_old = f.voidage;
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        f.voidage[g.cell(i, j, k)] =
            0.7 + 0.2 * std::sin(1.3 * i + 0.7 * j * (n + 1) + 0.4 * k + 0.1 * n);
}

}  // namespace

TEST(GasSolver3D, LayersAlikeWithFreeSlipPlatesAreTheGridOneCellThick) {
  GasGrid flat{6, 12, 0.018, 0.036, 0.003};
  GasGrid thick = flat;
  thick.ny = 3;
  thick.thickness = 0.006;
  const GasSolverSettings s =
      settings(params::SideWallCondition::kNoSlip, params::SideWallCondition::kFreeSlip);
  GasSolver flat_solver(flat, air(), s), thick_solver(thick, air(), s);
  GasField f2 = flat_solver.initial_field(), f3 = thick_solver.initial_field();
  MomentumExchange m2, m3;
  packed_region(flat, false, false, f2, m2);
  packed_region(thick, false, false, f3, m3);
  for (int n = 0; n < 30; ++n) {
    ASSERT_TRUE(flat_solver.step(f2, m2, kDt).ok());
    ASSERT_TRUE(thick_solver.step(f3, m3, kDt).ok());
  }
  double u_scale = 0.0, p_scale = 0.0;
  for (double w : f2.w) u_scale = std::max(u_scale, std::abs(w));
  for (std::size_t c = 0; c < flat.cells(); ++c)
    p_scale = std::max(p_scale, std::abs(f2.pressure[c] - s.outlet_pressure));
  ASSERT_GT(u_scale, 0.1);
  ASSERT_GT(p_scale, 1.0);
  for (int k = 0; k < flat.nz; ++k)
    for (int j = 0; j < thick.ny; ++j)
      for (int i = 0; i < flat.nx; ++i) {
        EXPECT_NEAR(f3.pressure[thick.cell(i, j, k)], f2.pressure[flat.cell(i, 0, k)],
                    1e-7 * p_scale);
        EXPECT_NEAR(f3.u[thick.x_face(i + 1, j, k)], f2.u[flat.x_face(i + 1, 0, k)],
                    1e-7 * u_scale);
        EXPECT_NEAR(f3.w[thick.z_face(i, j, k + 1)], f2.w[flat.z_face(i, 0, k + 1)],
                    1e-7 * u_scale);
      }
  for (double v : f3.v) EXPECT_NEAR(v, 0.0, 1e-7 * u_scale);
}

TEST(GasSolver3D, ExchangingXAndYExchangesUAndV) {
  // Grid a: 4 × 6 × 10 cells of 3 × 2 × 4 mm, the packed region at low x and low y; grid b:
  // the same turned about z (6 × 4 cells of 2 × 3 mm across). No-slip side walls
  // and free-slip plates in a become free-slip side walls and no-slip plates in b. Cells of
  // three different sizes, so that a dx where a dy belongs breaks the mirror.
  GasGrid a{4, 10, 0.012, 0.04, 0.012, 6};
  GasGrid b{6, 10, 0.012, 0.04, 0.012, 4};
  GasSolver sa(a, air(),
               settings(params::SideWallCondition::kNoSlip, params::SideWallCondition::kFreeSlip));
  GasSolver sb(b, air(),
               settings(params::SideWallCondition::kFreeSlip, params::SideWallCondition::kNoSlip));
  GasField fa = sa.initial_field(), fb = sb.initial_field();
  MomentumExchange ma, mb;
  packed_region(a, true, false, fa, ma);
  packed_region(b, true, true, fb, mb);
  for (int n = 0; n < 30; ++n) {
    ASSERT_TRUE(sa.step(fa, ma, kDt).ok());
    ASSERT_TRUE(sb.step(fb, mb, kDt).ok());
  }
  double u_max = 0.0, v_max = 0.0;
  for (double u : fa.u) u_max = std::max(u_max, std::abs(u));
  for (double v : fa.v) v_max = std::max(v_max, std::abs(v));
  ASSERT_GT(u_max, 1e-3) << "the packed region must turn the gas sideways";
  ASSERT_GT(v_max, 1e-3) << "in both directions";
  // Cell (i, j, k) of a is cell (j, i, k) of b; a's x-face (i, j, k) is b's y-face (j, i, k).
  for (int k = 0; k < a.nz; ++k)
    for (int j = 0; j < a.ny; ++j)
      for (int i = 0; i < a.nx; ++i) {
        EXPECT_NEAR(fa.pressure[a.cell(i, j, k)], fb.pressure[b.cell(j, i, k)], 1e-6);
        EXPECT_NEAR(fa.w[a.z_face(i, j, k + 1)], fb.w[b.z_face(j, i, k + 1)], 1e-8);
        EXPECT_NEAR(fa.u[a.x_face(i, j, k)], fb.v[b.y_face(j, i, k)], 1e-8);
        EXPECT_NEAR(fa.v[a.y_face(i, j, k)], fb.u[b.x_face(j, i, k)], 1e-8);
      }
}

TEST(GasSolver3D, ContinuityHoldsPerCellWithVoidageVaryingInEveryDirection) {
  GasGrid g{5, 8, 0.015, 0.024, 0.012, 4};
  GasSolver solver(
      g, air(), settings(params::SideWallCondition::kNoSlip, params::SideWallCondition::kNoSlip));
  GasField f = solver.initial_field();
  const MomentumExchange none(g.cells());
  for (int n = 0; n < 10; ++n) {
    move_bed(g, f, n);
    ASSERT_TRUE(solver.step(f, none, kDt).ok());
    const std::vector<double> r = energy::continuity_residual(f, 0.3, kDt);
    const double inlet_flux = 0.5 * g.dx() * g.dy();  // U A_z per cell [m³/s]
    for (double rc : r) ASSERT_LT(std::abs(rc), 1e-8 * inlet_flux);
  }
  double v_max = 0.0;
  for (double v : f.v) v_max = std::max(v_max, std::abs(v));
  EXPECT_GT(v_max, 1e-3) << "voidage varying in y must move gas in y";
  for (int k = 0; k < g.nz; ++k)
    for (int i = 0; i < g.nx; ++i) {
      EXPECT_EQ(f.v[g.y_face(i, 0, k)], 0.0) << "front plate";
      EXPECT_EQ(f.v[g.y_face(i, g.ny, k)], 0.0) << "back plate";
    }
}

TEST(GasSolver3D, RefusesAFieldOfAnotherThickness) {
  GasGrid g{4, 6, 0.012, 0.018, 0.009, 3};
  GasSolver solver(
      g, air(), settings(params::SideWallCondition::kNoSlip, params::SideWallCondition::kNoSlip));
  GasGrid other = g;
  other.ny = 2;
  GasField f(other, 101325.0, 300.0);
  const Status s = solver.step(f, MomentumExchange{}, kDt);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("4 x 3 x 6"), std::string::npos) << s.error().message;
}

TEST(GasEnergy3D, UniformTemperatureStaysUniformAndTheLedgerCloses) {
  GasGrid g{5, 8, 0.015, 0.024, 0.012, 4};
  const GasProperties gas = air();
  GasSolver solver(
      g, gas, settings(params::SideWallCondition::kNoSlip, params::SideWallCondition::kNoSlip));
  constexpr double kT0 = 350.0, kTin = 400.0, kU = 0.5, kFloor = 0.3;
  energy::GasEnergySolver at_t0(g, gas.density, gas.heat_capacity, gas.conductivity, kU, kT0,
                                kFloor);
  energy::GasEnergySolver heated(g, gas.density, gas.heat_capacity, gas.conductivity, kU, kTin,
                                 kFloor);
  GasField f = solver.initial_field();
  for (std::size_t c = 0; c < g.cells(); ++c)
    f.temperature[c] = kT0 + 5.0 * std::sin(0.9 * static_cast<double>(c));
  std::vector<double> uniform(g.cells(), kT0);
  const MomentumExchange none(g.cells());
  std::vector<double> uptake(g.cells());
  for (int n = 0; n < 20; ++n) {
    const double h0 = heated.gas_enthalpy(f);  // ε of the previous step: this step's ε^n
    move_bed(g, f, n);
    ASSERT_TRUE(solver.step(f, none, kDt).ok());

    // The same flow carrying T0 in from the inlet: T0 everywhere, always.
    GasField same = f;
    same.temperature = uniform;
    ASSERT_TRUE(at_t0.step(same, {}, kDt).ok());
    for (double t : same.temperature) ASSERT_NEAR(t, kT0, 1e-9 * kT0) << "step " << n;
    uniform = same.temperature;

    // A hot inlet and particles taking heat in some cells, giving it in others.
    for (std::size_t c = 0; c < g.cells(); ++c)
      uptake[c] = 2e5 * std::sin(0.4 * static_cast<double>(c) + 0.3 * n);  // [W/m³]
    ASSERT_TRUE(heated.step(f, uptake, kDt).ok());
    const energy::EnergyLedger& s = heated.last_step();
    const double closure =
        std::abs((heated.gas_enthalpy(f) - h0) - (s.inflow_j - s.outflow_j - s.to_particles_j));
    EXPECT_LT(closure, 1e-12 * h0) << "step " << n;
    const double inlet_area = g.dx() * g.dy() * static_cast<double>(g.layer_cells());
    EXPECT_NEAR(s.inflow_j, gas.density * gas.heat_capacity * kU * inlet_area * kTin * kDt,
                1e-13 * s.inflow_j);
  }
}

// A jet through the middle of the distributor (gas/inlet_jet.h): its faces get the jet's
// velocity, the others the inlet's; continuity and the enthalpy ledger hold face by face.
TEST(InletJet3D, BlowsThroughItsOrificeOnlyAndKeepsTheBalances) {
  GasGrid g{6, 8, 0.018, 0.024, 0.018, 6};  // 3 mm cells
  params::InletJetParams jet;
  jet.enabled = true;
  jet.x = jet.y = 0.009;
  jet.width = 0.006;  // the four cells around the middle
  jet.velocity = 3.0;
  jet.start = 0.1;
  jet.duration = 0.05;
  const std::vector<std::size_t> faces = jet_faces(g, jet);
  ASSERT_EQ(faces.size(), 4u);
  for (std::size_t f : faces) {
    const int i = static_cast<int>(f % 6), j = static_cast<int>(f / 6);
    EXPECT_TRUE((i == 2 || i == 3) && (j == 2 || j == 3)) << f;
  }
  EXPECT_FALSE(jet_open(jet, 0.099));
  EXPECT_TRUE(jet_open(jet, 0.1));
  EXPECT_TRUE(jet_open(jet, 0.149));
  EXPECT_FALSE(jet_open(jet, 0.151));
  GasGrid flat{6, 8, 0.018, 0.024, 0.001};
  EXPECT_EQ(jet_faces(flat, jet).size(), 2u) << "one cell thick, y is not looked at";

  const GasProperties gas = air();
  GasSolver solver(
      g, gas, settings(params::SideWallCondition::kNoSlip, params::SideWallCondition::kNoSlip));
  energy::GasEnergySolver energy(g, gas.density, gas.heat_capacity, gas.conductivity, 0.5, 400.0,
                                 0.3);
  const std::vector<double> profile = inlet_profile(g, 0.5, faces, jet.velocity);
  solver.set_inlet_profile(profile);
  energy.set_inlet_profile(profile);
  GasField f = solver.initial_field();
  const MomentumExchange none(g.cells());
  for (int n = 0; n < 5; ++n) {
    const double h0 = energy.gas_enthalpy(f);
    move_bed(g, f, n);
    ASSERT_TRUE(solver.step(f, none, kDt).ok());
    const std::vector<double> r = energy::continuity_residual(f, 0.3, kDt);
    for (double rc : r) ASSERT_LT(std::abs(rc), 1e-8 * 3.0 * g.dx() * g.dy());
    ASSERT_TRUE(energy.step(f, {}, kDt).ok());
    const energy::EnergyLedger& s = energy.last_step();
    const double inflow = gas.density * gas.heat_capacity * g.dx() * g.dy() * 400.0 * kDt *
                          (0.5 * (36.0 - 4.0) + 3.0 * 4.0);
    EXPECT_NEAR(s.inflow_j, inflow, 1e-13 * inflow);
    const double closure =
        std::abs((energy.gas_enthalpy(f) - h0) - (s.inflow_j - s.outflow_j - s.to_particles_j));
    EXPECT_LT(closure, 1e-12 * h0);
  }
  for (std::size_t c = 0; c < g.layer_cells(); ++c) {
    const bool in_jet = std::find(faces.begin(), faces.end(), c) != faces.end();
    EXPECT_NEAR(f.w[c] * (0.5 * (std::max(f.voidage[c], 0.3) + std::max(f.voidage[c], 0.3))),
                in_jet ? 3.0 : 0.5, 1e-12)
        << "ε_f w = U_f at distributor face " << c;
  }
  // A profile of the wrong size is refused, naming the count.
  solver.set_inlet_profile(std::vector<double>(3, 1.0));
  const Status wrong = solver.step(f, none, kDt);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message.find("(36)"), std::string::npos) << wrong.error().message;
}
