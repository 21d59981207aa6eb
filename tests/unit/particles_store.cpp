// ParticleStore: masses and inertia from radius and density; field listing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hotbed/core/constants.h"
#include "hotbed/particles/particle_store.h"

using hotbed::Vec3;
using hotbed::particles::ParticleStore;

TEST(ParticleStore, MassAndInertiaOfPaperSpheres) {
  ParticleStore p;
  p.add(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.5e-3, 920.0, 368.15, 0);
  p.add(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 0.4e-3, 920.0, 368.15, 0);
  // PHYSICS.md §8: 4.817e-7 kg and 2.466e-7 kg.
  EXPECT_NEAR(p.mass[0], 4.817e-7, 0.0005e-7);
  EXPECT_NEAR(p.mass[1], 2.466e-7, 0.0005e-7);
  EXPECT_DOUBLE_EQ(p.inertia[0], 0.4 * p.mass[0] * 0.25e-6);
  EXPECT_EQ(p.body[0], -1);
  // The frozen coupling values start empty (drag and heat of no CFD step yet).
  EXPECT_EQ(p.drag_coefficient[0], 0.0);
  EXPECT_EQ(p.heat_coefficient[0], 0.0);
  EXPECT_EQ(p.gas_temperature[0], 0.0);
  EXPECT_EQ(p.heat_sum[0], 0.0);
}

TEST(ParticleStore, ListsEveryFieldOnce) {
  ParticleStore p;
  p.resize(3);
  std::vector<std::string> names;
  p.for_each_field([&](const char* name, auto span) {
    names.emplace_back(name);
    EXPECT_EQ(span.size(), 3u) << name;
  });
  EXPECT_EQ(names.size(), 18u);
}

TEST(ParticleStore, PermuteMovesEveryFieldAndKeepsIds) {
  ParticleStore p;
  for (int i = 0; i < 3; ++i)
    p.add(Vec3(i, 0, 0), Vec3::Zero(), Vec3::Zero(), 1e-3 * (i + 1), 920.0, 300.0 + i, 0);
  p.heat_sum = {10.0, 11.0, 12.0};
  const std::vector<std::int32_t> old_of_new{2, 0, 1};
  p.permute(old_of_new);
  EXPECT_EQ(p.id, (std::vector<std::int32_t>{2, 0, 1}));
  EXPECT_DOUBLE_EQ(p.position[0].x(), 2.0);
  EXPECT_DOUBLE_EQ(p.radius[1], 1e-3);
  EXPECT_DOUBLE_EQ(p.temperature[2], 301.0);
  EXPECT_EQ(p.heat_sum, (std::vector<double>{12.0, 10.0, 11.0}));
  EXPECT_EQ(p.index_by_id(), (std::vector<std::int32_t>{1, 2, 0}));
}
