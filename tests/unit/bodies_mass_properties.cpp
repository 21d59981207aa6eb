// Mass properties of multi-sphere clumps against closed forms and a direct sum (PHYSICS.md §6).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bodies_support.h"
#include "hotbed/bodies/mass_properties.h"
#include "hotbed/core/constants.h"

namespace {

using bodies_support::clump_positions;
using bodies_support::clump_radii;
using hotbed::kPi;
using hotbed::Mat3;
using hotbed::Quat;
using hotbed::Vec3;
using hotbed::bodies::compute_mass_properties;
using hotbed::bodies::MassProperties;

// Eigen-decomposition and sums of a handful of terms: round-off of order 1e-15; 1e-12 leaves
// room for the solver's iterations while any missing factor or term is an O(1) error.
constexpr double kRoundOff = 1e-12;

double sphere_mass(double r) { return bodies_support::kDensity * 4.0 / 3.0 * kPi * r * r * r; }

std::vector<double> masses_of(const std::vector<double>& radii) {
  std::vector<double> m;
  for (const double r : radii) m.push_back(sphere_mass(r));
  return m;
}

// Independent component-wise sum I_ij = Σ [(2/5) m r² δ_ij + m (|d|² δ_ij − d_i d_j)].
Mat3 direct_inertia(const std::vector<Vec3>& x, const std::vector<double>& m,
                    const std::vector<double>& r, const Vec3& c) {
  Mat3 inertia;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (std::size_t k = 0; k < x.size(); ++k) {
        const Vec3 d = x[k] - c;
        const double delta = i == j ? 1.0 : 0.0;
        s += 0.4 * m[k] * r[k] * r[k] * delta + m[k] * (d.dot(d) * delta - d[i] * d[j]);
      }
      inertia(i, j) = s;
    }
  }
  return inertia;
}

// The principal frame must be a proper rotation that reproduces I and the member positions.
void expect_consistent_frame(const MassProperties& mp, const std::vector<Vec3>& x,
                             const std::vector<double>& m, const std::vector<double>& r) {
  const Mat3 rot = mp.orientation.toRotationMatrix();
  EXPECT_NEAR(rot.determinant(), 1.0, kRoundOff) << "principal frame must be right-handed";
  EXPECT_NEAR((rot.transpose() * rot - Mat3::Identity()).norm(), 0.0, kRoundOff);
  const Mat3 rebuilt = rot * mp.principal_moments.asDiagonal() * rot.transpose();
  const double scale = mp.principal_moments.maxCoeff();
  EXPECT_LE((rebuilt - direct_inertia(x, m, r, mp.center)).norm(), kRoundOff * scale);
  EXPECT_LE(mp.principal_moments[0], mp.principal_moments[1]);
  EXPECT_LE(mp.principal_moments[1], mp.principal_moments[2]);

  // Offsets: x_k = x_c + R b_k, Σ m_k b_k = 0, and the body-frame tensor of the offsets is
  // diagonal with the principal moments on it.
  ASSERT_EQ(mp.offsets.size(), x.size());
  Vec3 first_moment = Vec3::Zero();
  double size = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) size = std::max(size, mp.offsets[k].norm());
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_LE((mp.center + rot * mp.offsets[k] - x[k]).norm(), kRoundOff * size);
    first_moment += m[k] * mp.offsets[k];
  }
  EXPECT_LE(first_moment.norm(), kRoundOff * mp.mass * size);
  std::vector<Vec3> body_frame(mp.offsets.begin(), mp.offsets.end());
  const Mat3 body_inertia = direct_inertia(body_frame, m, r, Vec3::Zero());
  EXPECT_LE((body_inertia - Mat3(mp.principal_moments.asDiagonal())).norm(), kRoundOff * scale);
}

TEST(MassProperties, TwoEqualTouchingSpheres) {
  const double r = 5e-4;
  const Vec3 c(0.01, 0.02, 0.03);
  const Vec3 axis = Vec3(1.0, 2.0, -0.5).normalized();
  const std::vector<Vec3> x{c - r * axis, c + r * axis};
  const std::vector<double> radii{r, r};
  const std::vector<double> m = masses_of(radii);
  const MassProperties mp = compute_mass_properties(x, m, radii);

  const double m1 = m[0];
  EXPECT_NEAR(mp.mass, 2.0 * m1, kRoundOff * m1);
  EXPECT_LE((mp.center - c).norm(), kRoundOff * r);
  // Along the line of centres only the spheres' own inertia; across it plus 2 m r² (Steiner).
  const double i_axis = 2.0 * 0.4 * m1 * r * r;
  const double i_perp = 2.0 * 0.4 * m1 * r * r + 2.0 * m1 * r * r;
  EXPECT_NEAR(mp.principal_moments[0], i_axis, kRoundOff * i_perp);
  EXPECT_NEAR(mp.principal_moments[1], i_perp, kRoundOff * i_perp);
  EXPECT_NEAR(mp.principal_moments[2], i_perp, kRoundOff * i_perp);
  // The first principal axis is the line of centres.
  const Vec3 e1 = mp.orientation.toRotationMatrix().col(0);
  EXPECT_NEAR(std::abs(e1.dot(axis)), 1.0, kRoundOff);
  expect_consistent_frame(mp, x, m, radii);
}

TEST(MassProperties, AsymmetricClumpMatchesDirectSum) {
  const std::vector<double> radii = clump_radii();
  const std::vector<Vec3> x = clump_positions(Vec3(0.02, 0.0005, 0.05));
  const std::vector<double> m = masses_of(radii);
  const MassProperties mp = compute_mass_properties(x, m, radii);

  double m_sum = 0.0;
  Vec3 moment = Vec3::Zero();
  for (std::size_t k = 0; k < x.size(); ++k) {
    m_sum += m[k];
    moment += m[k] * x[k];
  }
  EXPECT_NEAR(mp.mass, m_sum, kRoundOff * m_sum);
  EXPECT_LE((mp.center - moment / m_sum).norm(), kRoundOff * radii[0]);
  const Mat3 direct = direct_inertia(x, m, radii, mp.center);
  EXPECT_LE((mp.inertia - direct).norm(), kRoundOff * direct.norm());
  // The clump is genuinely asymmetric: three well separated moments.
  EXPECT_GT(mp.principal_moments[1] / mp.principal_moments[0], 1.05);
  EXPECT_GT(mp.principal_moments[2] / mp.principal_moments[1], 1.05);
  expect_consistent_frame(mp, x, m, radii);
}

TEST(MassProperties, FrameIsRightHandedForManyOrientations) {
  // Rotated and mirrored copies of the clump: the eigenvector basis comes out left-handed for
  // some of them, and the stored frame must still be a proper rotation.
  const std::vector<double> radii = clump_radii();
  const std::vector<double> m = masses_of(radii);
  const std::vector<Vec3> base = clump_positions(Vec3::Zero());
  for (int n = 0; n < 48; ++n) {
    const Quat turn =
        Quat(Eigen::AngleAxisd(0.37 * n, Vec3(std::sin(n), 1.0, std::cos(2.0 * n)).normalized()));
    const double mirror = n % 2 == 0 ? 1.0 : -1.0;
    std::vector<Vec3> x;
    for (const Vec3& b : base) x.push_back(turn * Vec3(mirror * b.x(), b.y(), b.z()));
    const MassProperties mp = compute_mass_properties(x, m, radii);
    expect_consistent_frame(mp, x, m, radii);
  }
}

TEST(MassProperties, FromParticleStoreMembers) {
  hotbed::particles::ParticleStore p;
  const std::vector<double> radii = clump_radii();
  const std::vector<Vec3> x = clump_positions(Vec3(0.01, 0.0, 0.02));
  p.add(Vec3(1.0, 1.0, 1.0), Vec3::Zero(), Vec3::Zero(), 1e-3, 920.0, 300.0, 0);  // not a member
  const std::vector<int> ids = bodies_support::add_spheres(p, x, radii);
  const std::vector<std::int32_t> members(ids.begin(), ids.end());
  const MassProperties from_store = compute_mass_properties(p, members);
  const MassProperties direct = compute_mass_properties(x, masses_of(radii), radii);
  EXPECT_NEAR(from_store.mass, direct.mass, kRoundOff * direct.mass);
  EXPECT_LE((from_store.center - direct.center).norm(), kRoundOff * radii[0]);
  EXPECT_LE((from_store.principal_moments - direct.principal_moments).norm(),
            kRoundOff * direct.principal_moments.norm());
}

}  // namespace
