// Cloud-in-cell deposition and interpolation on the gas grid (voidage_deposition.h).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "hotbed/coupling/voidage_deposition.h"

using namespace hotbed;
using namespace hotbed::coupling;

namespace {

gas::GasGrid paper_grid() { return gas::GasGrid{}; }  // 20 × 80 cells of 3 mm, 1 mm thick

double weight_sum(const CellWeights& c) {
  return c.weight[0] + c.weight[1] + c.weight[2] + c.weight[3];
}

/// Weight that `c` puts on `cell` (summing repeated entries).
double weight_on(const CellWeights& c, std::size_t cell) {
  double w = 0.0;
  for (int j = 0; j < c.count; ++j) {
    if (static_cast<std::size_t>(c.cell[j]) == cell) w += c.weight[j];
  }
  return w;
}

}  // namespace

TEST(Deposition, WeightsSumToOneEverywhereIncludingOutside) {
  const gas::GasGrid g = paper_grid();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(-0.01, g.width + 0.01), uz(-0.01, g.height + 0.01);
  for (int n = 0; n < 20000; ++n) {
    const CellWeights c = deposit_weights(g, Vec3(ux(rng), 0.0, uz(rng)));
    EXPECT_NEAR(weight_sum(c), 1.0, 1e-15);
    for (int j = 0; j < c.count; ++j) {
      ASSERT_GE(c.cell[j], 0);
      ASSERT_LT(static_cast<std::size_t>(c.cell[j]), g.cells());
      ASSERT_GE(c.weight[j], 0.0);
    }
  }
}

TEST(Deposition, PointAtACellCentreDepositsFullyIntoThatCell) {
  const gas::GasGrid g = paper_grid();
  for (int i : {0, 1, 7, 19}) {
    for (int k : {0, 1, 40, 79}) {
      const CellWeights c = deposit_weights(g, Vec3(g.cell_x(i), 0.0, g.cell_z(k)));
      EXPECT_NEAR(weight_on(c, g.cell(i, 0, k)), 1.0, 1e-14) << i << "," << k;
    }
  }
  particles::ParticleStore p;
  p.add(Vec3(g.cell_x(3), 5e-4, g.cell_z(10)), Vec3::Zero(), Vec3::Zero(), 5e-4, 920.0, 300.0, 0);
  std::vector<double> eps;
  deposit_voidage(g, p, eps);
  ASSERT_EQ(eps.size(), g.cells());
  const double vp = 4.0 / 3.0 * 3.14159265358979323846 * 1.25e-10;  // r = 0.5 mm
  const double vc = 3e-3 * 3e-3 * 1e-3;
  for (std::size_t c = 0; c < g.cells(); ++c) {
    const double expected = (c == g.cell(3, 0, 10)) ? 1.0 - vp / vc : 1.0;
    EXPECT_NEAR(eps[c], expected, 1e-14) << c;
  }
  EXPECT_NEAR(eps[g.cell(3, 0, 10)], 1.0 - 0.058177641733144, 1e-12);  // V_p/V_c = 5.8178 %
}

TEST(Deposition, BilinearWeightsBetweenFourCentres) {
  const gas::GasGrid g = paper_grid();
  // A quarter cell right of centre (2, 3) and half a cell above it.
  const CellWeights c =
      deposit_weights(g, Vec3(g.cell_x(2) + 0.25 * g.dx(), 0.0, g.cell_z(3) + 0.5 * g.dz()));
  EXPECT_NEAR(weight_on(c, g.cell(2, 0, 3)), 0.75 * 0.5, 1e-14);
  EXPECT_NEAR(weight_on(c, g.cell(3, 0, 3)), 0.25 * 0.5, 1e-14);
  EXPECT_NEAR(weight_on(c, g.cell(2, 0, 4)), 0.75 * 0.5, 1e-14);
  EXPECT_NEAR(weight_on(c, g.cell(3, 0, 4)), 0.25 * 0.5, 1e-14);
}

TEST(Deposition, WeightsOutsideTheDomainFoldIntoTheBoundaryCells) {
  const gas::GasGrid g = paper_grid();
  // Within half a cell of the left wall and of the distributor, a quarter cell above the centre
  // row 0 in z: the corner cell holds everything that would fall beyond the wall.
  const CellWeights a = deposit_weights(g, Vec3(0.2 * g.dx(), 0.0, g.cell_z(0) + 0.25 * g.dz()));
  EXPECT_NEAR(weight_on(a, g.cell(0, 0, 0)), 0.75, 1e-14);
  EXPECT_NEAR(weight_on(a, g.cell(0, 0, 1)), 0.25, 1e-14);
  // Top right corner: all in cell (19, 79).
  const CellWeights b = deposit_weights(g, Vec3(g.width - 1e-4, 0.0, g.height - 1e-4));
  EXPECT_NEAR(weight_on(b, g.cell(19, 0, 79)), 1.0, 1e-15);
  // Outside the domain: clamped onto the boundary.
  const CellWeights c = deposit_weights(g, Vec3(-0.5, 0.0, g.cell_z(5)));
  EXPECT_NEAR(weight_on(c, g.cell(0, 0, 5)), 1.0, 1e-14);
  const CellWeights d = deposit_weights(g, Vec3(g.cell_x(4), 0.0, g.height + 3.0));
  EXPECT_NEAR(weight_on(d, g.cell(4, 0, 79)), 1.0, 1e-15);
}

TEST(Deposition, ConservesTheTotalParticleVolumeNearEveryWallAndCorner) {
  const gas::GasGrid g = paper_grid();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> r01(0.0, 1.0);
  particles::ParticleStore p;
  double total = 0.0;
  const auto add = [&](double x, double z) {
    const double r = 4e-4 + 1e-4 * r01(rng);
    p.add(Vec3(x, 5e-4, z), Vec3::Zero(), Vec3::Zero(), r, 920.0, 300.0, 0);
    total += 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
  };
  // Dense near the walls, but no cell over-full (there the voidage stops at 0).
  for (int n = 0; n < 3000; ++n) add(g.width * r01(rng), g.height * r01(rng));  // anywhere
  const double near = 2e-3;                                                     // < one cell
  for (int n = 0; n < 5; ++n) {
    add(near * r01(rng), g.height * r01(rng));            // left wall
    add(g.width - near * r01(rng), g.height * r01(rng));  // right wall
    add(g.width * r01(rng), near * r01(rng));             // distributor
    add(g.width * r01(rng), g.height - near * r01(rng));  // top
    add(near * r01(rng), near * r01(rng));                // four corners
    add(g.width - near * r01(rng), near * r01(rng));
    add(near * r01(rng), g.height - near * r01(rng));
    add(g.width - near * r01(rng), g.height - near * r01(rng));
  }
  add(0.0, 0.0);  // exactly on the corners and walls
  add(g.width, g.height);
  add(g.width, 0.0);
  add(0.0, g.height);
  add(-1e-4, 0.1);  // slightly outside (clamped in)
  add(g.width + 1e-4, 0.1);
  std::vector<double> eps;
  deposit_voidage(g, p, eps);
  for (double e : eps) ASSERT_GT(e, 0.0) << "the test needs every cell below full";
  double deposited = 0.0;
  for (double e : eps) deposited += (1.0 - e) * g.cell_volume();
  EXPECT_NEAR(deposited / total, 1.0, 1e-12);
}

TEST(Deposition, OverpackedCellHasNoGasButNeverLessThanNone) {
  const gas::GasGrid g = paper_grid();
  particles::ParticleStore p;
  for (int n = 0; n < 40; ++n) {  // 40 × 5.82 % of the cell volume at its centre
    p.add(Vec3(g.cell_x(5), 5e-4, g.cell_z(5)), Vec3::Zero(), Vec3::Zero(), 5e-4, 920.0, 300.0, 0);
  }
  std::vector<double> eps;
  deposit_voidage(g, p, eps);
  EXPECT_EQ(eps[g.cell(5, 0, 5)], 0.0) << "1 − 40 × 5.82 % = −1.33 is stored as 0";
  EXPECT_NEAR(eps[g.cell(4, 0, 5)], 1.0, 1e-12) << "the neighbours get none of it";
}

TEST(Interpolation, LinearCellFieldIsExactInTheInterior) {
  const gas::GasGrid g = paper_grid();
  const auto phi = [](double x, double z) { return 0.7 + 3.0 * x - 11.0 * z; };
  std::vector<double> values(g.cells());
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i) values[g.cell(i, 0, k)] = phi(g.cell_x(i), g.cell_z(k));
  }
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(g.cell_x(0), g.cell_x(g.nx - 1));
  std::uniform_real_distribution<double> uz(g.cell_z(0), g.cell_z(g.nz - 1));
  for (int n = 0; n < 5000; ++n) {
    const double x = ux(rng), z = uz(rng);
    EXPECT_NEAR(interpolate_cell_field(g, values, Vec3(x, 0.0, z)), phi(x, z), 1e-13);
  }
  // Beyond the outermost centres the field is constant (folded weights).
  EXPECT_NEAR(interpolate_cell_field(g, values, Vec3(0.0, 0.0, g.cell_z(9))),
              phi(g.cell_x(0), g.cell_z(9)), 1e-13);
}

TEST(Interpolation, GasVelocityReproducesLinearFaceFields) {
  const gas::GasGrid g = paper_grid();
  gas::GasField f(g, 101325.0, 383.15);
  const auto u_of = [](double x, double z) { return 0.2 - 4.0 * x + 2.5 * z; };
  const auto w_of = [](double x, double z) { return 0.75 + 6.0 * x - 1.5 * z; };
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i <= g.nx; ++i) f.u[g.x_face(i, 0, k)] = u_of(i * g.dx(), g.cell_z(k));
  }
  for (int k = 0; k <= g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i) f.w[g.z_face(i, 0, k)] = w_of(g.cell_x(i), k * g.dz());
  }
  std::mt19937_64 rng(5);
  // Where both face families surround the point: x ∈ [dx/2, W − dx/2], z ∈ [dz/2, H − dz/2].
  std::uniform_real_distribution<double> ux(g.cell_x(0), g.cell_x(g.nx - 1));
  std::uniform_real_distribution<double> uz(g.cell_z(0), g.cell_z(g.nz - 1));
  for (int n = 0; n < 5000; ++n) {
    const double x = ux(rng), z = uz(rng);
    const Vec3 v = interpolate_gas_velocity(f, Vec3(x, 0.0, z));
    EXPECT_NEAR(v.x(), u_of(x, z), 1e-13);
    EXPECT_EQ(v.y(), 0.0);
    EXPECT_NEAR(v.z(), w_of(x, z), 1e-13);
  }
  // u is linear up to the walls (the wall faces are data), w up to the inlet and outlet.
  EXPECT_NEAR(interpolate_gas_velocity(f, Vec3(0.0, 0.0, 0.1)).x(), u_of(0.0, 0.1), 1e-13);
  EXPECT_NEAR(interpolate_gas_velocity(f, Vec3(g.width, 0.0, 0.1)).x(), u_of(g.width, 0.1), 1e-13);
  EXPECT_NEAR(interpolate_gas_velocity(f, Vec3(0.03, 0.0, 0.0)).z(), w_of(0.03, 0.0), 1e-13);
  EXPECT_NEAR(interpolate_gas_velocity(f, Vec3(0.03, 0.0, g.height)).z(), w_of(0.03, g.height),
              1e-13);
  // Outside: clamped onto the boundary.
  const Vec3 out = interpolate_gas_velocity(f, Vec3(-1.0, 0.0, g.height + 1.0));
  const Vec3 edge = interpolate_gas_velocity(f, Vec3(0.0, 0.0, g.height));
  EXPECT_EQ(out.x(), edge.x());
  EXPECT_EQ(out.z(), edge.z());
}

TEST(Interpolation, NoSlipWallFacesPullTheGasToZeroAtTheWall) {
  const gas::GasGrid g = paper_grid();
  gas::GasField f(g, 101325.0, 383.15);
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 1; i < g.nx; ++i) f.u[g.x_face(i, 0, k)] = 1.0;  // walls i = 0, nx stay 0
  }
  EXPECT_NEAR(interpolate_gas_velocity(f, Vec3(0.0, 0.0, 0.1)).x(), 0.0, 1e-15);
  EXPECT_NEAR(interpolate_gas_velocity(f, Vec3(0.5 * g.dx(), 0.0, 0.1)).x(), 0.5, 1e-14);
  EXPECT_NEAR(interpolate_gas_velocity(f, Vec3(g.width - 0.25 * g.dx(), 0.0, 0.1)).x(), 0.25,
              1e-14);
  EXPECT_NEAR(interpolate_gas_velocity(f, Vec3(0.03, 0.0, 0.1)).x(), 1.0, 1e-15);
}
