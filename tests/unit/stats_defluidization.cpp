// Defluidization index: 0 for a carried, bubbling, moving bed, 1 for a defluidized one; each
// indicator moves it by a quarter; a still pressure counts as no bubbles.
#include <gtest/gtest.h>

#include "hotbed/stats/defluidization.h"
#include "hotbed/stats/pressure_spread.h"

using namespace hotbed;

namespace {

gas::GasGrid grid() {
  gas::GasGrid g;  // the paper's grid: 3 mm rows, bottom layer below 6 mm
  return g;
}

// Spheres in the bottom layer (z = 2 mm) with speed `speed`; every other one in a body if
// `glued`; one sphere high up that never counts.
particles::ParticleStore bed(double speed, bool glued) {
  particles::ParticleStore p;
  for (int i = 0; i < 10; ++i) {
    p.add(Vec3(0.003 * i + 0.001, 5e-4, 0.002), Vec3(0, 0, speed), Vec3::Zero(), 5e-4, 920, 368, 0);
    if (glued && i % 2 == 0) p.body[i] = 0;
  }
  p.add(Vec3(0.03, 5e-4, 0.05), Vec3::Zero(), Vec3::Zero(), 5e-4, 920, 368, 0);  // above
  return p;
}

stats::BedStats bed_stats(double ratio, double bubbles) {
  stats::BedStats b;
  b.pressure_drop_ratio = ratio;
  b.bubble_fraction = bubbles;
  return b;
}

}  // namespace

TEST(Defluidization, ZeroForAFluidizedBedAndOneForADefluidizedOne) {
  const auto free = stats::defluidization(bed(0.2, false), grid(), bed_stats(1.02, 0.2));
  EXPECT_EQ(free.index, 0.0);
  const auto dead = stats::defluidization(bed(0.0, true), grid(), bed_stats(0.0, 0.0));
  EXPECT_DOUBLE_EQ(dead.support_loss, 1.0);
  EXPECT_DOUBLE_EQ(dead.no_bubbles, 1.0);
  EXPECT_DOUBLE_EQ(dead.immobile_bottom, 1.0);
  EXPECT_DOUBLE_EQ(dead.agglomerated_bottom, 0.5);  // every other sphere of the layer
  EXPECT_DOUBLE_EQ(dead.index, 0.875);
}

TEST(Defluidization, AGluedBedTheGasCannotLiftCountsAsUnsupported) {
  // A bubbling bed's ΔP scatters around W/A: up to 25 % above it counts nothing.
  EXPECT_EQ(stats::defluidization(bed(0.2, false), grid(), bed_stats(1.2, 0.2)).support_loss, 0.0);
  // Twice the weight, as through a fixed bed above Umf (the bed held by its bridges): all.
  EXPECT_DOUBLE_EQ(stats::defluidization(bed(0.0, false), grid(), bed_stats(2.0, 0.0)).support_loss,
                   1.0);
  EXPECT_NEAR(stats::defluidization(bed(0.0, false), grid(), bed_stats(1.625, 0.0)).support_loss,
              0.5, 1e-12);
  EXPECT_DOUBLE_EQ(stats::defluidization(bed(0.0, false), grid(), bed_stats(3.0, 0.0)).support_loss,
                   1.0);
}

TEST(Defluidization, EachIndicatorCountsAQuarter) {
  // Gas carries 60 % of the weight, no bubbles, spheres moving, none glued.
  const auto d = stats::defluidization(bed(0.2, false), grid(), bed_stats(0.6, 0.0));
  EXPECT_NEAR(d.support_loss, 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(d.no_bubbles, 1.0);
  EXPECT_DOUBLE_EQ(d.immobile_bottom, 0.0);
  EXPECT_NEAR(d.index, 0.35, 1e-12);
  // Half the bubbling fraction: half the indicator.
  EXPECT_NEAR(stats::defluidization(bed(0.2, false), grid(), bed_stats(1.0, 0.025)).no_bubbles, 0.5,
              1e-12);
}

TEST(Defluidization, AStillPressureCountsAsNoBubblesWhereAVoidRemains) {
  // A locked bed around a void that no longer moves: 5 % of the cells are void (a bubbling
  // bed's share, so the bubble fraction alone says "bubbling"), but the pressure is still.
  const auto locked = bed_stats(0.9, stats::kBubblingFraction);
  const auto alone = stats::defluidization(bed(0.2, false), grid(), locked);
  EXPECT_DOUBLE_EQ(alone.no_bubbles, 0.0);
  const auto still = stats::defluidization(bed(0.2, false), grid(), locked, 0.0);
  EXPECT_DOUBLE_EQ(still.still_pressure, 1.0);
  EXPECT_DOUBLE_EQ(still.no_bubbles, 1.0);
  EXPECT_NEAR(still.index - alone.index, 0.25, 1e-12);
  // A bubbling bed's fluctuating pressure changes nothing.
  const auto bubbling = stats::defluidization(bed(0.2, false), grid(), locked, 0.05);
  EXPECT_DOUBLE_EQ(bubbling.no_bubbles, 0.0);
  EXPECT_DOUBLE_EQ(bubbling.index, alone.index);
  // With fewer bubbles than that, the larger of the two indicators counts.
  const auto few = stats::defluidization(bed(0.2, false), grid(),
                                         bed_stats(0.9, 0.25 * stats::kBubblingFraction), 0.008);
  EXPECT_NEAR(few.no_bubbles, 0.75, 1e-12);
}

TEST(Defluidization, TheBottomLayersTemperatureIsItsMassWeightedMean) {
  auto p = bed(0.2, false);
  // The layer's spheres at 370 K but one heavier sphere (twice the density) at 400 K; the
  // sphere high up at 300 K does not count.
  for (std::size_t i = 0; i < p.size(); ++i) p.temperature[i] = 370.0;
  p.mass[3] *= 2.0;
  p.temperature[3] = 400.0;
  p.temperature[10] = 300.0;
  const auto d = stats::defluidization(p, grid(), bed_stats(1.0, 0.2));
  EXPECT_NEAR(d.bottom_temperature, (9 * 370.0 + 2 * 400.0) / 11.0, 1e-9);
}
