// PHYSICS.md §9 item 8: gas through a fixed bed (particles frozen on a lattice, no gravity).
// In a uniform bed the steady gas momentum balance is −dp/dz = K w with K = β (the deposited
// Σ V_p/((1−ε) V_c) is 1) and w = U/ε, so with the Ergun branch of the Gidaspow drag
//   −dp/dz = β U/ε = 150 μ (1−ε)² U/(ε³ d²) + 1.75 ρ (1−ε) U²/(ε³ d)      (Ergun 1952)
// The check is within 3 % at three superficial speeds spanning the viscous and the inertial
// regime. The bed is uniform by construction (the lattice spacing divides the cells), so what
// is left is the projection's round-off; 3 % is the PHYSICS.md tolerance, and a wrong factor
// (ε³ against ε², the 1.75 term, the interstitial velocity) moves the result by far more.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "hotbed/coupling/drag_coupling.h"
#include "hotbed/coupling/voidage_deposition.h"
#include "hotbed/gas/gas_solver.h"

using namespace hotbed;

namespace {

constexpr double kDiameter = 0.5e-3;  // d [m]
constexpr double kSpacing = 0.5e-3;   // lattice spacing in x, y and z [m]; divides the cells
constexpr double kBedTop = 0.03;      // [m]
constexpr double kBedTop3D = 0.012;   // [m], 8 cell layers of the 3-D grid

gas::GasGrid grid() {
  gas::GasGrid g;
  g.nx = 10;
  g.nz = 20;
  g.width = 0.03;
  g.height = 0.06;
  g.thickness = 1e-3;
  return g;
}

// 4 × 4 × 16 cells of 1.5 mm (three spacings) over 6 × 6 × 24 mm.
gas::GasGrid grid_3d() { return gas::GasGrid{4, 16, 0.006, 0.024, 0.006, 4}; }

// Spheres at rest on a cubic lattice below `top`, through the thickness (two layers in 1 mm).
particles::ParticleStore lattice_bed(const gas::GasGrid& g, double top = kBedTop) {
  particles::ParticleStore p;
  for (double z = 0.5 * kSpacing; z < top; z += kSpacing)
    for (double x = 0.5 * kSpacing; x < g.width; x += kSpacing)
      for (double y = 0.5 * kSpacing; y < g.thickness; y += kSpacing)
        p.add(Vec3(x, y, z), Vec3::Zero(), Vec3::Zero(), 0.5 * kDiameter, 920.0, 300.0, 0);
  return p;
}

double ergun_gradient(double eps, double u, double rho, double mu) {
  const double e3 = eps * eps * eps;
  return 150.0 * (1 - eps) * (1 - eps) * mu * u / (e3 * kDiameter * kDiameter) +
         1.75 * rho * (1 - eps) * u * u / (e3 * kDiameter);
}

}  // namespace

TEST(ErgunFixedBed, PressureGradientMatchesErgunAtThreeSpeeds) {
  const gas::GasGrid g = grid();
  particles::ParticleStore bed = lattice_bed(g);
  const gas::GasProperties air{0.9213, 1.85e-5, 0.029, 1800.0};
  // Two spheres of π d³/6 per d² · t column of the lattice: ε = 1 − π/6 exactly.
  const double eps = 1.0 - std::numbers::pi / 6.0;

  for (double u : {0.05, 0.2, 0.6}) {
    gas::GasSolverSettings s;
    s.inlet_superficial_velocity = u;
    s.gravity = Vec3::Zero();
    s.side_walls = params::SideWallCondition::kFreeSlip;
    gas::GasSolver solver(g, air, s);
    gas::GasField f = solver.initial_field();
    coupling::deposit_voidage(g, bed, f.voidage);
    f.voidage_old = f.voidage;
    // The deposited bed is uniform: every cell row inside it has ε = 1 − π/6.
    for (int k = 0; k < 9; ++k) ASSERT_NEAR(f.voidage[g.cell(3, 0, k)], eps, 1e-12) << "row " << k;

    coupling::DragCoupling drag(g, air.density, air.viscosity, params::DragModel::kGidaspow, 0.3);
    for (int step = 0; step < 300; ++step) {
      drag.freeze(f, bed);
      ASSERT_TRUE(solver.step(f, drag.exchange(bed, 0.0), 1e-4).ok());
    }

    // Gradient between rows 2 and 7, well inside the bed (its top cell row is 9).
    const int i = g.nx / 2;
    const double gradient =
        -(f.pressure[g.cell(i, 0, 7)] - f.pressure[g.cell(i, 0, 2)]) / (5.0 * g.dz());
    const double expected = ergun_gradient(eps, u, air.density, air.viscosity);
    std::printf("U = %.2f m/s: -dp/dz = %.6g Pa/m, Ergun %.6g Pa/m, ratio %.5f\n", u, gradient,
                expected, gradient / expected);
    EXPECT_NEAR(gradient / expected, 1.0, 0.03)
        << "U = " << u << " m/s: " << gradient << " Pa/m, Ergun " << expected << " Pa/m";
    EXPECT_NEAR(f.w[g.z_face(i, 0, 5)], u / eps, 1e-6 * u) << "interstitial velocity in the bed";
  }
}

// docs/validation.md §14: the same through a fixed 3-D packed bed, on a grid more than one cell
// thick with no-slip walls on all four sides. Spheres at rest on a cubic lattice (d = 0.5 mm,
// spacing d, ε = 1 − π/6 = 0.4764), no gravity. Away from the walls the steady momentum
// balance is −dp/dz = K w, w = U/ε, and the Ergun branch of the Gidaspow drag gives
//   −dp/dz = 150 μ (1−ε)² U/(ε³ d²) + 1.75 ρ (1−ε) U²/(ε³ d)      (Ergun 1952)
// checked within 5 % at six superficial speeds from the viscous to the inertial regime
// (Re_p = ρ U d/μ from 0.5 to 15). Against the drag, the walls' friction is small: on the
// grid it slows the corner cells' gas by about 0.1 % and speeds the middle ones as much, so
// what the check sees is the trilinear deposition in three directions, the y terms of the
// momentum equation and the 7-point pressure equation.
TEST(ErgunFixedBed3D, PressureGradientMatchesErgunFromViscousToInertial) {
  const gas::GasGrid g = grid_3d();
  particles::ParticleStore bed = lattice_bed(g, kBedTop3D);
  const gas::GasProperties air{0.9213, 1.85e-5, 0.029, 1800.0};
  const double eps = 1.0 - std::numbers::pi / 6.0;

  for (double u : {0.02, 0.05, 0.1, 0.2, 0.4, 0.6}) {
    gas::GasSolverSettings s;
    s.inlet_superficial_velocity = u;
    s.gravity = Vec3::Zero();
    s.side_walls = params::SideWallCondition::kNoSlip;
    s.front_back_walls = params::SideWallCondition::kNoSlip;
    gas::GasSolver solver(g, air, s);
    gas::GasField f = solver.initial_field();
    coupling::deposit_voidage(g, bed, f.voidage);
    f.voidage_old = f.voidage;
    // Uniform in every cell of the bed's lower seven layers, walls and corners included.
    for (int k = 0; k < 7; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
          ASSERT_NEAR(f.voidage[g.cell(i, j, k)], eps, 1e-12) << i << "," << j << "," << k;

    coupling::DragCoupling drag(g, air.density, air.viscosity, params::DragModel::kGidaspow, 0.3);
    for (int step = 0; step < 300; ++step) {
      drag.freeze(f, bed);
      ASSERT_TRUE(solver.step(f, drag.exchange(bed, 0.0), 1e-4).ok());
    }

    // Gradient between layers 1 and 5, mean over the layer. The bed's top layer is 7, and the
    // spheres of layer 6 see a voidage interpolated towards it, so their drag is lower: the
    // face between layers 5 and 6 would take 0.4 % off the mean gradient.
    double gradient = 0.0;
    for (std::size_t c = 0; c < g.layer_cells(); ++c) {
      const std::size_t low = c + g.layer_cells(), high = c + 5 * g.layer_cells();
      gradient += -(f.pressure[high] - f.pressure[low]) / (4.0 * g.dz());
    }
    gradient /= static_cast<double>(g.layer_cells());
    const double expected = ergun_gradient(eps, u, air.density, air.viscosity);
    std::printf("U = %.2f m/s (Re_p %.1f): -dp/dz = %.6g Pa/m, Ergun %.6g Pa/m, ratio %.5f\n", u,
                air.density * u * kDiameter / air.viscosity, gradient, expected,
                gradient / expected);
    EXPECT_NEAR(gradient / expected, 1.0, 0.05)
        << "U = " << u << " m/s: " << gradient << " Pa/m, Ergun " << expected << " Pa/m";
    // The interstitial velocity is U/ε in a corner cell and in the middle alike.
    EXPECT_NEAR(f.w[g.z_face(0, 0, 4)], u / eps, 5e-3 * u / eps) << "corner";
    EXPECT_NEAR(f.w[g.z_face(1, 2, 4)], u / eps, 5e-3 * u / eps) << "inside";
  }
}
