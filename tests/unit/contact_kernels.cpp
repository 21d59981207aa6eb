// Contact kernels against closed forms (PHYSICS.md §2).
#include <gtest/gtest.h>

#include <cmath>

#include "hotbed/contact/contact_model.h"
#include "hotbed/contact/normal_spring_dashpot.h"
#include "hotbed/contact/plane_contact.h"
#include "hotbed/contact/sphere_contact.h"
#include "hotbed/contact/tangential_history.h"
#include "hotbed/contact/walls.h"

using namespace hotbed;
using namespace hotbed::contact;

TEST(NormalSpringDashpot, DampingRatioOfThePaper) {
  EXPECT_NEAR(damping_ratio(0.9), 0.0335, 0.00005);  // PHYSICS.md §2
  EXPECT_DOUBLE_EQ(damping_ratio(1.0), 0.0);
  // η_n = 2 ζ √(m* kn)
  const double m = 4.817e-7;
  EXPECT_NEAR(damping_per_sqrt_mass(800, 0.9) * std::sqrt(m),
              2.0 * damping_ratio(0.9) * std::sqrt(m * 800), 1e-15);
}

TEST(NormalSpringDashpot, CollisionTimesOfThePaper) {
  const double m1 = 920.0 * 4.0 / 3.0 * kPi * std::pow(0.5e-3, 3);
  const double m2 = 920.0 * 4.0 / 3.0 * kPi * std::pow(0.4e-3, 3);
  // PHYSICS.md §2: 5.45e-5 s, 3.90e-5 s, 7.71e-5 s (three digits).
  EXPECT_NEAR(collision_time(800, 0.9, reduced_mass(m1, m1)), 5.45e-5, 0.005e-5);
  EXPECT_NEAR(collision_time(800, 0.9, reduced_mass(m2, m2)), 3.90e-5, 0.005e-5);
  EXPECT_NEAR(collision_time(800, 0.9, m1), 7.71e-5, 0.005e-5);
}

TEST(TangentialHistory, SticksBelowTheCoulombLimit) {
  const TangentialCoefficients c{200.0, 1e-4, 0.3};
  Vec3 shear = Vec3::Zero();
  const Vec3 n(0, 0, 1), v_t(0.01, 0, 0);
  const Vec3 f = tangential_force(c, n, v_t, 1.0, 1e-6, shear);
  EXPECT_NEAR(shear.x(), 1e-8, 1e-22);
  EXPECT_NEAR(f.x(), -200.0 * 1e-8 - 1e-4 * 0.01, 1e-18);
  EXPECT_DOUBLE_EQ(f.y(), 0.0);
}

TEST(TangentialHistory, SlidesAtTheCoulombLimit) {
  const TangentialCoefficients c{200.0, 1e-4, 0.3};
  Vec3 shear(0.0, 0.01, 0.0);  // far beyond μ f_n / kt
  const Vec3 n(0, 0, 1);
  const double f_n = 0.5;
  const Vec3 f = tangential_force(c, n, Vec3::Zero(), f_n, 1e-6, shear);
  EXPECT_NEAR(f.norm(), 0.3 * f_n, 1e-15);
  EXPECT_LT(f.y(), 0.0) << "friction opposes the displacement";
  EXPECT_NEAR(shear.norm(), 0.3 * f_n / 200.0, 1e-15);
}

TEST(TangentialHistory, RotatesIntoTheTangentPlaneKeepingLength) {
  const TangentialCoefficients c{200.0, 0.0, 10.0};
  Vec3 shear(1e-6, 0, 0);
  const Vec3 n = Vec3(1, 0, 1).normalized();  // the contact has rolled by 45°
  tangential_force(c, n, Vec3::Zero(), 1.0, 1e-6, shear);
  EXPECT_NEAR(shear.dot(n), 0.0, 1e-20);
  EXPECT_NEAR(shear.norm(), 1e-6, 1e-18);
}

TEST(SphereContact, NormalForceRepelsAndDamps) {
  ContactModel m = make_contact_model(params::ContactParams{});
  Vec3 shear = Vec3::Zero();
  const Vec3 n(1, 0, 0);  // j lies at +x
  // Approaching (v_i − v_j along +n): spring and damping both push i towards −x.
  const double me = 2.4e-7;
  const auto c = sphere_contact(m, 0.3, n, 1e-5, 5e-4, 5e-4, Vec3(0.1, 0, 0), Vec3::Zero(),
                                Vec3::Zero(), Vec3::Zero(), me, 1e-7, shear);
  const double eta = m.damping_per_sqrt_mass * std::sqrt(me);
  EXPECT_NEAR(c.force_on_i.x(), -(800.0 * 1e-5 + eta * 0.1), 1e-15);
  EXPECT_NEAR(c.torque_on_i.norm(), 0.0, 1e-20);
}

TEST(SphereContact, FrictionSpinsASlidingSphereTowardsRolling) {
  ContactModel m = make_contact_model(params::ContactParams{});
  Vec3 shear = Vec3::Zero();
  const Vec3 n(0, 0, -1);  // the floor lies below
  const double r = 5e-4;
  const auto c = sphere_contact(m, 0.3, n, 1e-6, r, 0.0, Vec3(0.1, 0, 0), Vec3::Zero(),
                                Vec3::Zero(), Vec3::Zero(), 4.8e-7, 1e-7, shear);
  EXPECT_LT(c.force_on_i.x(), 0.0) << "friction decelerates";
  // Rolling in +x needs ω along +y (v + ω × (−r ẑ) = 0).
  EXPECT_GT(c.torque_on_i.y(), 0.0);
  EXPECT_NEAR(c.torque_on_i.y(), -r * c.force_on_i.x(), 1e-18) << "lever arm is r";
}

TEST(Walls, OverlapAndOrientation) {
  params::GeometryParams g;
  const WallSet set = make_walls(g);
  ASSERT_EQ(set.count, 5);
  EXPECT_DOUBLE_EQ(wall_overlap(set.walls[0], 2e-4, 5e-4), 3e-4);           // x = 0
  EXPECT_NEAR(wall_overlap(set.walls[1], 0.06 - 2e-4, 5e-4), 3e-4, 1e-17);  // x = width
  EXPECT_LT(wall_overlap(set.walls[4], 0.01, 5e-4), 0.0);                   // above the plate
  g.walls.y_low = false;
  const WallSet fewer = make_walls(g);
  EXPECT_EQ(fewer.count, 4);
  EXPECT_EQ(fewer.slot[2], 3) << "slots keep their meaning when a wall is off";
}

TEST(PlaneContact, EqualsTheGeneralSphereContactWithAWallAsSphere) {
  const ContactModel m = make_contact_model(params::ContactParams{});
  const double r = 4e-4, mass = 2.466e-7, overlap = 3e-6;
  const Vec3 v(0.03, -0.02, 0.05), w(40.0, -25.0, 10.0);
  const double eta = m.damping_per_sqrt_mass * std::sqrt(mass);
  for (double outward : {-1.0, 1.0}) {
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 n = Vec3::Zero();
      n[axis] = outward;
      Vec3 shear_general = Vec3::Zero(), shear_plane = Vec3::Zero();
      ContactForce general{}, plane{};
      for (int step = 0; step < 50; ++step) {  // sticking first, then sliding
        general = sphere_contact(m, m.wall_friction, n, overlap, r, 0.0, v, Vec3::Zero(), w,
                                 Vec3::Zero(), mass, 1e-5, shear_general);
        plane = ContactForce{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
        if (axis == 0)
          plane_contact<0>(m, outward, overlap, r, v, w, eta, 1e-5, shear_plane, plane.force_on_i,
                           plane.torque_on_i);
        else if (axis == 1)
          plane_contact<1>(m, outward, overlap, r, v, w, eta, 1e-5, shear_plane, plane.force_on_i,
                           plane.torque_on_i);
        else
          plane_contact<2>(m, outward, overlap, r, v, w, eta, 1e-5, shear_plane, plane.force_on_i,
                           plane.torque_on_i);
        for (int k = 0; k < 3; ++k) {
          ASSERT_NEAR(plane.force_on_i[k], general.force_on_i[k], 1e-15) << axis << " " << step;
          ASSERT_NEAR(plane.torque_on_i[k], general.torque_on_i[k], 1e-18) << axis << " " << step;
        }
      }
      EXPECT_NEAR((shear_plane - shear_general).norm(), 0.0, 1e-15);
      const Vec3 tangential = plane.force_on_i - plane.force_on_i[axis] * n.cwiseAbs();
      EXPECT_NEAR(tangential.norm(), 0.3 * 800.0 * overlap, 1e-12) << "the run ends sliding";
    }
  }
}
