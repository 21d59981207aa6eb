// BodyStore: adding bodies, removing them with compact indices, the field listing, check().
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "bodies_support.h"
#include "hotbed/bodies/body_store.h"

namespace {

using bodies_support::add_spheres;
using bodies_support::make_body;
using hotbed::Vec3;
using hotbed::bodies::BodyStore;
using hotbed::particles::ParticleStore;

// Three two-sphere bodies (particles 0-1, 2-3, 4-5) and a free sphere (6).
void three_bodies(BodyStore& bodies, ParticleStore& p) {
  const std::vector<double> r{4e-4, 5e-4};
  for (int b = 0; b < 3; ++b) {
    const Vec3 start(0.003 * b, 0.0, 0.01);
    make_body(bodies, p, {start, start + Vec3(9e-4, 0.0, 0.0)}, r, Vec3(0.1 * b, 0.0, 0.0),
              Vec3(0.0, 0.0, 10.0 * b));
  }
  add_spheres(p, {Vec3(0.02, 0.0, 0.01)}, {5e-4});
}

TEST(BodyStore, AddSetsMembersAndPasses) {
  BodyStore bodies;
  ParticleStore p;
  three_bodies(bodies, p);
  ASSERT_EQ(bodies.size(), 3u);
  EXPECT_EQ(bodies.member_count(), 6u);
  EXPECT_EQ(bodies.member_begin, (std::vector<std::int32_t>{0, 2, 4, 6}));
  for (int k = 0; k < 6; ++k) EXPECT_EQ(p.body[k], k / 2);
  EXPECT_EQ(p.body[6], -1);
  EXPECT_TRUE(bodies.check(p).ok()) << bodies.check(p).error().to_string();
}

TEST(BodyStore, RemoveKeepsIndicesCompact) {
  BodyStore bodies;
  ParticleStore p;
  three_bodies(bodies, p);
  const Vec3 x2 = bodies.position[2];
  const Vec3 l2 = bodies.angular_momentum[2];
  const std::vector<std::int32_t> gone{0};
  bodies.remove(gone, p);
  ASSERT_EQ(bodies.size(), 2u);
  EXPECT_EQ(bodies.member_begin, (std::vector<std::int32_t>{0, 2, 4}));
  EXPECT_EQ(bodies.member_particle, (std::vector<std::int32_t>{2, 3, 4, 5}));
  // Old body 2 is now body 1, with its state intact.
  EXPECT_EQ(bodies.position[1], x2);
  EXPECT_EQ(bodies.angular_momentum[1], l2);
  EXPECT_EQ(p.body, (std::vector<std::int32_t>{-1, -1, 0, 0, 1, 1, -1}));
  EXPECT_TRUE(bodies.check(p).ok()) << bodies.check(p).error().to_string();

  const std::vector<std::int32_t> both{1, 0, 1};
  bodies.remove(both, p);
  EXPECT_EQ(bodies.size(), 0u);
  EXPECT_EQ(bodies.member_begin, (std::vector<std::int32_t>{0}));
  for (const std::int32_t b : p.body) EXPECT_EQ(b, -1);
  EXPECT_TRUE(bodies.check(p).ok());
}

TEST(BodyStore, ListsEveryFieldWithItsLength) {
  BodyStore bodies;
  ParticleStore p;
  three_bodies(bodies, p);
  std::map<std::string, std::size_t> lengths;
  bodies.for_each_field([&](const char* name, auto span) { lengths[name] = span.size(); });
  EXPECT_EQ(lengths.size(), 12u);
  for (const char* name : {"position", "velocity", "angular_momentum", "angular_velocity",
                           "principal_inertia", "force", "torque", "orientation", "mass"}) {
    EXPECT_EQ(lengths[name], 3u) << name;
  }
  EXPECT_EQ(lengths["member_begin"], 4u);
  EXPECT_EQ(lengths["member_offset"], 6u);
  EXPECT_EQ(lengths["member_particle"], 6u);

  // A reload through the listing (resize, then copy every span) gives back the same store.
  BodyStore copy;
  copy.resize(bodies.size(), bodies.member_count());
  std::vector<std::vector<double>> flat;
  const BodyStore& source = bodies;
  source.for_each_field([&](const char*, auto span) {
    std::vector<double> values;
    for (const auto& v : span) {
      if constexpr (std::is_arithmetic_v<std::decay_t<decltype(v)>>) {
        values.push_back(static_cast<double>(v));
      } else {
        for (int i = 0; i < v.size(); ++i) values.push_back(v[i]);
      }
    }
    flat.push_back(values);
  });
  std::size_t field = 0;
  copy.for_each_field([&](const char*, auto span) {
    std::size_t j = 0;
    for (auto& v : span) {
      if constexpr (std::is_arithmetic_v<std::decay_t<decltype(v)>>) {
        v = static_cast<std::decay_t<decltype(v)>>(flat[field][j++]);
      } else {
        for (int i = 0; i < v.size(); ++i) v[i] = flat[field][j++];
      }
    }
    ++field;
  });
  EXPECT_TRUE(copy.check(p).ok()) << copy.check(p).error().to_string();
  EXPECT_EQ(copy.member_particle, bodies.member_particle);
  EXPECT_EQ(copy.orientation, bodies.orientation);
  EXPECT_EQ(copy.angular_momentum, bodies.angular_momentum);
}

TEST(BodyStore, CheckNamesInconsistencies) {
  BodyStore bodies;
  ParticleStore p;
  three_bodies(bodies, p);
  p.body[6] = 1;  // a free sphere claiming a body
  EXPECT_FALSE(bodies.check(p).ok());
  p.body[6] = -1;
  p.body[3] = 2;  // a member pointing at the wrong body
  const auto status = bodies.check(p);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("particle 3"), std::string::npos) << status.error().message;
  p.body[3] = 1;
  bodies.orientation[0] *= 1.001;
  EXPECT_FALSE(bodies.check(p).ok());
}

}  // namespace
