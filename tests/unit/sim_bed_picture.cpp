// The bed's picture of a snapshot (sim/bed_picture.h): every sphere with its centre in x–z, its
// radius and temperature, and the number of spheres in its body (1 for a free sphere).
#include <gtest/gtest.h>

#include "hotbed/particles/particle_store.h"
#include "hotbed/sim/bed_picture.h"

using namespace hotbed;

TEST(BedPicture, EverySphereWithTheSizeOfItsBody) {
  particles::ParticleStore p;  // three free spheres and a body of two
  for (int i = 0; i < 5; ++i)
    p.add(Vec3(0.001 * (i + 1), 5e-4, 0.002 * (i + 1)), Vec3::Zero(), Vec3::Zero(), 5e-4, 920,
          368.15 + i, 0);
  p.body[1] = p.body[3] = 0;
  const sim::BedPicture picture = sim::bed_picture(p, 2.5, 0.06, 0.24);
  ASSERT_EQ(picture.x.size(), 5u);
  EXPECT_EQ(picture.body_size, (std::vector<std::int32_t>{1, 2, 1, 2, 1}));
  EXPECT_FLOAT_EQ(picture.x[2], 0.003f);
  EXPECT_FLOAT_EQ(picture.z[4], 0.010f);
  EXPECT_FLOAT_EQ(picture.radius[0], 5e-4f);
  EXPECT_FLOAT_EQ(picture.temperature[2], 370.15f);
  EXPECT_EQ(picture.time, 2.5);
  EXPECT_EQ(picture.width, 0.06);
  EXPECT_EQ(picture.height, 0.24);
}
