// The wall history in one column per wall slot (contact/wall_history.h): reordering moves a
// sphere's history of every wall with it, and the sphere-major copies that files store
// round-trip exactly.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "hotbed/contact/wall_history.h"

using namespace hotbed;
using contact::kWallSlots;
using contact::WallHistory;

namespace {

WallHistory numbered(std::size_t n) {
  WallHistory h;
  h.reset(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int w = 0; w < kWallSlots; ++w) {
      h.shear[w][i] = Vec3(static_cast<double>(i), w, 0.5 * i + w);
      h.touching[w][i] = (i + w) % 2;
    }
  return h;
}

}  // namespace

TEST(WallHistory, ReorderMovesEverySlotWithItsSphere) {
  WallHistory h = numbered(4);
  h.reorder(std::vector<std::int32_t>{3, 1});  // spheres 0 and 2 gone
  ASSERT_EQ(h.spheres(), 2u);
  for (int w = 0; w < kWallSlots; ++w) {
    EXPECT_EQ(h.shear[w][0], Vec3(3, w, 1.5 + w));
    EXPECT_EQ(h.shear[w][1], Vec3(1, w, 0.5 + w));
    EXPECT_EQ(h.touching[w][0], (3 + w) % 2);
    EXPECT_EQ(h.touching[w][1], (1 + w) % 2);
  }
}

TEST(WallHistory, SphereMajorCopiesRoundTrip) {
  const WallHistory h = numbered(5);
  const std::vector<Vec3> shear = h.shear_by_sphere();
  const std::vector<std::uint8_t> touching = h.touching_by_sphere();
  ASSERT_EQ(shear.size(), 5u * kWallSlots);
  // Entry i · kWallSlots + w, as checkpoints have always stored it.
  EXPECT_EQ(shear[3 * kWallSlots + 4], Vec3(3, 4, 5.5));
  EXPECT_EQ(touching[2 * kWallSlots + 1], 1);
  WallHistory back;
  back.assign_by_sphere(shear, touching);
  EXPECT_EQ(back.shear, h.shear);
  EXPECT_EQ(back.touching, h.touching);
  EXPECT_EQ(back.contacts(), h.contacts());
}

TEST(WallHistory, ClearErasesOneContact) {
  WallHistory h = numbered(3);
  const std::int64_t before = h.contacts();
  ASSERT_EQ(h.touching[1][0], 1);
  h.clear(1, 0);
  EXPECT_EQ(h.shear[1][0], Vec3::Zero());
  EXPECT_EQ(h.touching[1][0], 0);
  EXPECT_EQ(h.contacts(), before - 1);
}
