// The monolayer's 3-D voidage (monolayer_voidage.h, Hoomans et al. 1996): the densest
// monolayer maps onto the densest bulk packing, an empty cell stays empty, and a sphere at a
// cell centre takes its projected area, not its volume, from the cell.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "hotbed/coupling/monolayer_voidage.h"
#include "hotbed/coupling/voidage_deposition.h"

using namespace hotbed;
using namespace hotbed::coupling;

TEST(MonolayerVoidage, HexagonalMonolayerGivesTheFccVoidage) {
  const double hexagonal_solid = std::numbers::pi / (2.0 * std::sqrt(3.0));  // 0.9069
  const double fcc = 1.0 - std::numbers::pi / (3.0 * std::sqrt(2.0));        // 0.2595
  EXPECT_NEAR(monolayer_to_bulk_voidage(1.0 - hexagonal_solid), fcc, 2e-5);
  EXPECT_NEAR(monolayer_to_bulk_voidage(1.0 - hexagonal_solid), 0.2595, 1e-4);
}

TEST(MonolayerVoidage, EndsAndShapeOfTheConversion) {
  EXPECT_DOUBLE_EQ(monolayer_to_bulk_voidage(1.0), 1.0);            // no spheres: no solid
  EXPECT_NEAR(monolayer_to_bulk_voidage(0.0), 1.0 - 0.8574, 1e-4);  // all solid
  // 1 − ε_3D grows as (1 − ε_2D)^1.5: half the area solid gives 0.8574 · 0.3536 solid.
  EXPECT_NEAR(1.0 - monolayer_to_bulk_voidage(0.5), 0.8574 * std::pow(0.5, 1.5), 1e-4);
  EXPECT_DOUBLE_EQ(monolayer_to_bulk_voidage(-0.2), monolayer_to_bulk_voidage(0.0));
}

TEST(MonolayerVoidage, ASphereAtACellCentreTakesItsProjectedArea) {
  const gas::GasGrid g;  // 3 mm cells, 1 mm thick
  particles::ParticleStore p;
  const double r = 5e-4;
  p.add(Vec3(g.cell_x(3), 5e-4, g.cell_z(10)), Vec3::Zero(), Vec3::Zero(), r, 920.0, 300.0, 0);
  std::vector<double> eps;
  deposit_monolayer_voidage(g, p, eps);
  const double area_voidage = 1.0 - std::numbers::pi * r * r / (g.dx() * g.dz());
  EXPECT_NEAR(eps[g.cell(3, 0, 10)], monolayer_to_bulk_voidage(area_voidage), 1e-14);
  EXPECT_DOUBLE_EQ(eps[g.cell(4, 0, 10)], 1.0);
  // The slab voidage of the same sphere is the larger one: its volume over the slab is the
  // smaller share (2/3 of the projected area times r over half the plate gap).
  std::vector<double> slab;
  deposit_voidage(g, p, slab);
  EXPECT_GT(slab[g.cell(3, 0, 10)], area_voidage);
}
