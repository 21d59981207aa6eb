// The component columns of the particle store (core/vec3_column.h): an element reads and
// writes as a Vec3, each component is its own aligned array, and the store's reordering keeps
// the three components of a sphere together.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "hotbed/core/vec3_column.h"
#include "hotbed/particles/particle_store.h"

using namespace hotbed;

TEST(Vec3Column, ElementsReadAndWriteAsVectors) {
  Vec3Column c;
  c.resize(3);
  c[1] = Vec3(1.0, 2.0, 3.0);
  c[1] += Vec3(0.5, -1.0, 0.25);
  c[2].z() = 7.0;
  c[2][0] = -4.0;
  add_scaled(c[0], 2.0, Vec3(1.0, 0.0, -1.0));
  EXPECT_EQ(Vec3(c[1]), Vec3(1.5, 1.0, 3.25));
  EXPECT_EQ(Vec3(c[2]), Vec3(-4.0, 0.0, 7.0));
  EXPECT_EQ(Vec3(c[0]), Vec3(2.0, 0.0, -2.0));
  // The components are the arrays a kernel reads.
  EXPECT_EQ(c.x[1], 1.5);
  EXPECT_EQ(c.y[1], 1.0);
  EXPECT_EQ(c.z[1], 3.25);
  EXPECT_EQ(c.component(2), c.z.data());
  const Vec3Column& read_only = c;
  EXPECT_EQ(read_only[1] - Vec3(1.5, 1.0, 3.25), Vec3::Zero());
  EXPECT_EQ((c[2] - c[1]).squaredNorm(), Vec3(-5.5, -1.0, 3.75).squaredNorm());
}

TEST(Vec3Column, ComponentsAreCacheLineAligned) {
  Vec3Column c;
  for (int k = 0; k < 37; ++k) c.push_back(Vec3(k, 2 * k, 3 * k));
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(c.component(k)) % 64, 0u) << "component " << k;
  EXPECT_EQ(c.size(), 37u);
}

TEST(Vec3Column, RoundTripsThroughWholeVectors) {
  const std::vector<Vec3> v{Vec3(1, 2, 3), Vec3(-1, 0.5, 1e-9), Vec3(4, 5, 6)};
  Vec3Column c;
  c.assign(std::span<const Vec3>(v));
  EXPECT_EQ(c.to_vectors(), v);
  std::vector<Vec3> seen;
  for (const Vec3& e : c) seen.push_back(e);
  EXPECT_EQ(seen, v);
}

TEST(Vec3Column, StoreReorderingMovesEveryComponentOfASphere) {
  particles::ParticleStore p;
  for (int k = 0; k < 4; ++k)
    p.add(Vec3(k, 10 + k, 20 + k), Vec3(-k, 0, k), Vec3(0, k, 0), 1e-3 * (k + 1), 1000, 300, 0);
  const std::vector<std::int32_t> old_of_new{2, 0, 3, 1};
  p.permute(old_of_new);
  for (int k = 0; k < 4; ++k) {
    const double o = old_of_new[k];
    EXPECT_EQ(p.position[k], Vec3(o, 10 + o, 20 + o)) << k;
    EXPECT_EQ(p.velocity[k], Vec3(-o, 0, o)) << k;
    EXPECT_EQ(p.angular_velocity[k], Vec3(0, o, 0)) << k;
    EXPECT_EQ(p.radius[k], 1e-3 * (o + 1)) << k;
    EXPECT_EQ(p.id[k], old_of_new[k]) << k;
  }
  p.select(std::vector<std::int32_t>{3, 0});  // two leave
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.position[0], Vec3(1, 11, 21));
  EXPECT_EQ(p.position[1], Vec3(2, 12, 22));
  EXPECT_EQ(p.position.x.size(), 2u);
  EXPECT_EQ(p.position.z.size(), 2u);
}
