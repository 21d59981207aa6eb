// Fluidization and temperature statistics against hand values: W/A, the bed height of a
// uniform column, the bubble fraction below it, row means, particle rows, the outlet mixing-cup
// temperature.
#include <gtest/gtest.h>

#include <cmath>

#include "hotbed/stats/bed_stats.h"
#include "hotbed/stats/temperature_profiles.h"

using namespace hotbed;

namespace {

gas::GasGrid small_grid() {
  gas::GasGrid g;
  g.nx = 2;
  g.nz = 4;
  g.width = 0.02;
  g.height = 0.04;  // rows of 10 mm
  g.thickness = 0.001;
  return g;
}

// Equal spheres evenly spaced in z from 0 to `height` (centres at (k + ½) h/n).
particles::ParticleStore column(int n, double height) {
  particles::ParticleStore p;
  for (int k = 0; k < n; ++k)
    p.add(Vec3(0.005, 5e-4, (k + 0.5) * height / n), Vec3::Zero(), Vec3::Zero(), 2e-4, 920.0,
          300.0 + k, 0);
  return p;
}

}  // namespace

TEST(BedStats, WeightPerAreaAndHeightOfAUniformColumn) {
  const particles::ParticleStore p = column(100, 0.03);
  const double mass = 100 * p.mass[0];
  EXPECT_NEAR(stats::bed_weight_per_area(p, 9.81, 0.02, 0.001), mass * 9.81 / 2e-5, 1e-12);
  EXPECT_NEAR(stats::bed_height(p), 0.03, 1e-12);  // twice the mean height
  // A larger sphere high up weighs in by its volume.
  particles::ParticleStore q = column(2, 0.02);  // centres 5 and 15 mm
  q.radius[1] = 2.0 * q.radius[0];               // 8 × the volume at 15 mm
  EXPECT_NEAR(stats::bed_height(q), 2.0 * (0.005 + 8 * 0.015) / 9, 1e-12);
}

TEST(BedStats, BubbleFractionCountsBedCellsAboveTheThreshold) {
  gas::GasField f(small_grid(), 101325.0, 300.0);
  std::fill(f.voidage.begin(), f.voidage.end(), 0.5);
  f.voidage[f.grid.cell(1, 0, 0)] = 0.9;                     // a bubble in the bed
  f.voidage[f.grid.cell(0, 0, 3)] = 0.9;                     // above the bed: not counted
  EXPECT_DOUBLE_EQ(stats::bubble_fraction(f, 0.025), 0.25);  // centres 5 and 15 mm: 4 cells
  EXPECT_DOUBLE_EQ(stats::bubble_fraction(f, 0.001), 0.0);   // no cell centre below
  const auto profile = stats::voidage_profile(f);
  EXPECT_DOUBLE_EQ(profile[0], 0.7);
  EXPECT_DOUBLE_EQ(profile[1], 0.5);
  EXPECT_DOUBLE_EQ(profile[3], 0.7);
  const stats::BedStats b = stats::compute_bed_stats(column(100, 0.03), f, 100.0, 9.81);
  EXPECT_NEAR(b.pressure_drop_ratio,
              100.0 / stats::bed_weight_per_area(column(100, 0.03), 9.81, 0.02, 0.001), 1e-12);
}

TEST(TemperatureProfiles, RowsAndTheOutletMixingCup) {
  gas::GasField f(small_grid(), 101325.0, 300.0);
  f.temperature[f.grid.cell(0, 0, 3)] = 310.0;
  f.temperature[f.grid.cell(1, 0, 3)] = 330.0;
  EXPECT_DOUBLE_EQ(stats::gas_temperature_profile(f)[3], 320.0);
  // Three times the outflow through the hotter cell: (1 · 310 + 3 · 330)/4.
  f.w[f.grid.z_face(0, 0, 4)] = 0.1;
  f.w[f.grid.z_face(1, 0, 4)] = 0.3;
  EXPECT_NEAR(stats::gas_outlet_temperature(f), 325.0, 1e-12);
  f.w[f.grid.z_face(0, 0, 4)] = f.w[f.grid.z_face(1, 0, 4)] = 0.0;  // nothing flows: the plain mean
  EXPECT_NEAR(stats::gas_outlet_temperature(f), 320.0, 1e-12);
  // Spheres at 300 + k, 4 per 10 mm row over 40 mm.
  const auto rows = stats::particle_temperature_profile(f.grid, column(16, 0.04));
  EXPECT_DOUBLE_EQ(rows[0], 301.5);
  EXPECT_DOUBLE_EQ(rows[3], 313.5);
  EXPECT_TRUE(std::isnan(stats::particle_temperature_profile(f.grid, column(4, 0.01))[2]));
}
