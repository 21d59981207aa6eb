// Rigid-body velocity Verlet with the NO_SQUISH free rotor: PHYSICS.md §9 item 4 (torque-free
// asymmetric clump), exact uniform acceleration, constant torque about a principal axis, the
// torque-free symmetric top against its closed form, member kinematics and force gathering.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "bodies_support.h"
#include "hotbed/bodies/rigid_integration.h"

namespace {

using bodies_support::clump_positions;
using bodies_support::clump_radii;
using bodies_support::make_body;
using hotbed::Mat3;
using hotbed::Quat;
using hotbed::Vec3;
using hotbed::bodies::BodyStore;
using hotbed::particles::ParticleStore;
namespace bodies = hotbed::bodies;

constexpr double kDt = 5e-7;  // the paper's DEM step [s]

// One DEM step in the order the time loop calls the pieces; `forces` fills the particle forces.
void step(BodyStore& b, ParticleStore& p, double dt,
          const std::function<void(ParticleStore&)>& forces) {
  bodies::initial_integrate(b, p, dt);
  forces(p);
  bodies::gather_forces(b, p);
  bodies::final_integrate(b, p, dt);
}

void no_forces(ParticleStore& p) {
  std::fill(p.force.begin(), p.force.end(), Vec3::Zero());
  std::fill(p.torque.begin(), p.torque.end(), Vec3::Zero());
}

// Angular momentum about the centre and rotational energy from the members' own velocities
// and spins, independent of the body's stored L.
struct MemberSums {
  Vec3 angular_momentum = Vec3::Zero();
  double rotational_energy = 0.0;
};
MemberSums member_sums(const BodyStore& b, const ParticleStore& p, std::size_t body) {
  MemberSums s;
  for (const std::int32_t k : b.members(body)) {
    const Vec3 d = p.position[k] - b.position[body];
    const Vec3 u = p.velocity[k] - b.velocity[body];
    const double own = 0.4 * p.mass[k] * p.radius[k] * p.radius[k];
    s.angular_momentum += p.mass[k] * d.cross(u) + own * p.angular_velocity[k];
    s.rotational_energy +=
        0.5 * p.mass[k] * u.squaredNorm() + 0.5 * own * p.angular_velocity[k].squaredNorm();
  }
  return s;
}

std::vector<double> pair_distances(const BodyStore& b, const ParticleStore& p) {
  std::vector<double> d;
  const auto m = b.members(0);
  for (std::size_t i = 0; i < m.size(); ++i) {
    for (std::size_t j = i + 1; j < m.size(); ++j) {
      d.push_back((p.position[m[i]] - p.position[m[j]]).norm());
    }
  }
  return d;
}

TEST(RigidIntegration, TorqueFreeAsymmetricClumpConservesMomentumAndEnergy) {
  // PHYSICS.md §9.4. Spin ≈ 1200 rad/s off the principal axes (about 10 turns in 1e5 steps).
  BodyStore b;
  ParticleStore p;
  make_body(b, p, clump_positions(Vec3(0.03, 0.0005, 0.06)), clump_radii(), Vec3(0.05, -0.02, 0.1),
            Vec3(700.0, -400.0, 900.0));
  const Vec3 inertia = b.principal_inertia[0];
  ASSERT_GT(inertia[1] / inertia[0], 1.05);
  ASSERT_GT(inertia[2] / inertia[1], 1.05);

  const Vec3 l0 = b.angular_momentum[0];
  const MemberSums s0 = member_sums(b, p, 0);
  const std::vector<double> d0 = pair_distances(b, p);
  double max_l = 0.0;
  double max_e = 0.0;
  double max_d = 0.0;
  double min_l1 = 1.0;
  double max_l1 = -1.0;
  no_forces(p);
  bodies::gather_forces(b, p);
  for (int n = 0; n < 100000; ++n) {
    step(b, p, kDt, no_forces);
    EXPECT_EQ(b.angular_momentum[0], l0) << "torque-free L must not change at all";
    const MemberSums s = member_sums(b, p, 0);
    max_l = std::max(max_l, (s.angular_momentum - l0).norm() / l0.norm());
    max_e = std::max(max_e, std::abs(s.rotational_energy / s0.rotational_energy - 1.0));
    const std::vector<double> d = pair_distances(b, p);
    for (std::size_t i = 0; i < d.size(); ++i) {
      max_d = std::max(max_d, std::abs(d[i] / d0[i] - 1.0));
    }
    const double l1 = (b.quaternion(0).conjugate() * l0).x() / l0.norm();
    min_l1 = std::min(min_l1, l1);
    max_l1 = std::max(max_l1, l1);
  }
  std::printf("torque-free clump, 1e5 steps: |dL|/|L| %.3e, |dE|/E %.3e, rigid %.3e\n", max_l,
              max_e, max_d);
  // The body really tumbles: L wanders in the body frame.
  EXPECT_GT(max_l1 - min_l1, 0.2);
  // PHYSICS.md §9.4 tolerances. The members' L differs from the stored L only by round-off in
  // ω = R I⁻¹ Rᵀ L; the energy error of a second-order splitting is bounded by O((ω Δt)²).
  EXPECT_LT(max_l, 1e-9);
  EXPECT_LT(max_e, 1e-6);
  // Members are placed from fixed offsets with an orthonormal R: distances change by round-off.
  EXPECT_LT(max_d, 1e-12);
}

TEST(RigidIntegration, SymmetricTopPrecessesAtClosedFormRate) {
  // Axisymmetric dumbbell: the symmetry axis e turns about L at Ω = |L| / I_perp exactly.
  const double r = 5e-4;
  BodyStore b;
  ParticleStore p;
  const Vec3 axis = Vec3(0.3, -0.2, 1.0).normalized();
  const Vec3 c(0.01, 0.0005, 0.02);
  make_body(b, p, {c - r * axis, c + r * axis}, {r, r}, Vec3::Zero(), Vec3(800.0, 300.0, -500.0));
  const Vec3 l0 = b.angular_momentum[0];
  const double i_perp = b.principal_inertia[0][1];
  const double rate = l0.norm() / i_perp;
  const Vec3 e0 = p.position[1] - p.position[0];
  no_forces(p);
  bodies::gather_forces(b, p);
  const int steps = 100000;
  double max_err = 0.0;
  for (int n = 1; n <= steps; ++n) {
    step(b, p, kDt, no_forces);
    if (n % 1000 != 0) continue;
    const Vec3 expected = Eigen::AngleAxisd(rate * kDt * n, l0.normalized()) * e0;
    max_err = std::max(max_err, (p.position[1] - p.position[0] - expected).norm() / e0.norm());
  }
  std::printf("symmetric top: %.1f rad of precession, max axis error %.3e\n", rate * kDt * steps,
              max_err);
  // The splitting's axis error stays of order (Ω Δt)² ≈ 2e-7 here (Ω ≈ 950 rad/s); 1e-5 bounds
  // it with margin while a wrong rate or sense of precession is an O(1) error.
  EXPECT_LT(max_err, 1e-5);
}

TEST(RigidIntegration, MemberVelocitiesMatchTheirMotion) {
  // Central differences of member positions against the rigid velocities v_k = V + ω × d_k:
  // catches a rotation in the wrong sense, which conserves L and E just as well.
  BodyStore b;
  ParticleStore p;
  make_body(b, p, clump_positions(Vec3(0.0, 0.0, 0.0)), clump_radii(), Vec3(0.1, 0.0, -0.2),
            Vec3(-300.0, 900.0, 600.0));
  no_forces(p);
  bodies::gather_forces(b, p);
  std::vector<Vec3> before(p.position);
  step(b, p, kDt, no_forces);
  double max_err = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const std::vector<Vec3> now(p.position);
    const std::vector<Vec3> v_now(p.velocity);
    step(b, p, kDt, no_forces);
    for (std::size_t k = 0; k < p.size(); ++k) {
      const Vec3 fd = (p.position[k] - before[k]) / (2.0 * kDt);
      const double scale = b.angular_velocity[0].norm() * clump_radii()[0];
      max_err = std::max(max_err, (fd - v_now[k]).norm() / scale);
      EXPECT_EQ(p.angular_velocity[k], b.angular_velocity[0]);
    }
    before = now;
  }
  // Central difference error ≈ (ω Δt)²/6 ≈ 5e-8; position round-off / Δt adds ≈ 1e-10.
  EXPECT_LT(max_err, 1e-6);
}

TEST(RigidIntegration, ConstantForceGivesExactUniformAcceleration) {
  BodyStore b;
  ParticleStore p;
  const Vec3 v0(0.1, 0.2, -0.3);
  make_body(b, p, clump_positions(Vec3(1e-3, 2e-3, -1e-3)), clump_radii(), v0, Vec3::Zero());
  const Vec3 x0 = b.position[0];
  const std::vector<Vec3> member_x0(p.position);
  const Vec3 accel(1.5, -9.81, 3.0);
  // f_k = m_k a, as gravity: no torque about the centre of mass.
  const auto gravity = [&](ParticleStore& q) {
    no_forces(q);
    for (std::size_t k = 0; k < q.size(); ++k) q.force[k] = q.mass[k] * accel;
  };
  gravity(p);
  bodies::gather_forces(b, p);
  const double dt = 1e-5;
  const int steps = 1000;
  for (int n = 0; n < steps; ++n) step(b, p, dt, gravity);
  const double t = dt * steps;
  const Vec3 shift = v0 * t + 0.5 * accel * t * t;
  // Velocity Verlet is exact for constant acceleration; the rest is round-off of 1000 sums.
  EXPECT_LE((b.position[0] - (x0 + shift)).norm(), 1e-12 * shift.norm());
  EXPECT_LE((b.velocity[0] - (v0 + accel * t)).norm(), 1e-12 * (v0 + accel * t).norm());
  // No torque, so no rotation: every member is shifted by the same vector.
  EXPECT_LT(b.angular_velocity[0].norm(), 1e-9);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_LE((p.position[k] - (member_x0[k] + shift)).norm(), 1e-12 * shift.norm());
    EXPECT_LE((p.velocity[k] - b.velocity[0]).norm(), 1e-9 * b.velocity[0].norm());
  }
}

TEST(RigidIntegration, TorqueAboutPrincipalAxisSpinsUpLinearly) {
  for (int axis = 0; axis < 3; ++axis) {
    BodyStore b;
    ParticleStore p;
    make_body(b, p, clump_positions(Vec3(0.01, 0.0, 0.0)), clump_radii(), Vec3::Zero(),
              Vec3::Zero());
    const Quat q0 = b.quaternion(0);
    const Vec3 e = q0.toRotationMatrix().col(axis);
    const double inertia = b.principal_inertia[0][axis];
    const double torque = 2e-9;  // [N m]
    // Torque on one member's centre, along the fixed principal axis.
    const auto spin_up = [&](ParticleStore& q) {
      no_forces(q);
      q.torque[2] = torque * e;
    };
    spin_up(p);
    bodies::gather_forces(b, p);
    const int steps = 20000;
    for (int n = 0; n < steps; ++n) step(b, p, kDt, spin_up);
    const double t = kDt * steps;
    const Vec3 w_expected = (torque * t / inertia) * e;
    // ω = T t / I and the angle ½ T t² / I are exact for Verlet under constant torque; round-
    // off over 2e4 steps stays below 1e-11.
    EXPECT_LE((b.angular_velocity[0] - w_expected).norm(), 1e-11 * w_expected.norm())
        << "axis " << axis;
    const double angle = 0.5 * torque * t * t / inertia;
    const Quat expected = q0 * Quat(Eigen::AngleAxisd(angle, Vec3::Unit(axis)));
    EXPECT_LT(expected.angularDistance(b.quaternion(0)), 1e-11 * angle) << "axis " << axis;
    for (std::size_t k = 0; k < p.size(); ++k) {
      EXPECT_EQ(p.angular_velocity[k], b.angular_velocity[0]);
    }
  }
}

TEST(RigidIntegration, GatherSumsForcesAndTorquesAboutTheCentre) {
  // Two equal spheres on the x axis about c: a force f ŷ on the +x sphere gives T = r f ẑ,
  // plus the member torques.
  const double r = 5e-4;
  BodyStore b;
  ParticleStore p;
  const Vec3 c(0.02, 0.01, 0.03);
  make_body(b, p, {c - Vec3(r, 0, 0), c + Vec3(r, 0, 0)}, {r, r}, Vec3::Zero(), Vec3::Zero());
  no_forces(p);
  const double f = 3e-6;
  p.force[1] = Vec3(0.0, f, 0.0);
  p.force[0] = Vec3(2e-6, 0.0, -1e-6);
  p.torque[0] = Vec3(1e-10, 0.0, 0.0);
  p.torque[1] = Vec3(0.0, 0.0, 2e-10);
  bodies::gather_forces(b, p);
  EXPECT_LE((b.force[0] - Vec3(2e-6, f, -1e-6)).norm(), 1e-15 * f);
  // Sphere 0 at −r x̂: (−r x̂) × (2e-6 x̂ − 1e-6 ẑ) = −r·1e-6 ŷ.
  const Vec3 t_expected = Vec3(1e-10, -r * 1e-6, r * f + 2e-10);
  EXPECT_LE((b.torque[0] - t_expected).norm(), 1e-12 * t_expected.norm());
}

TEST(RigidIntegration, ResultsDoNotDependOnThreadCount) {
  // Many bodies (enough to run the loops in parallel) integrated with one and with several
  // threads give identical bits.
#ifdef _OPENMP
  const int default_threads = omp_get_max_threads();
#endif
  const auto run = [](int threads) {
#ifdef _OPENMP
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
    BodyStore b;
    ParticleStore p;
    for (int i = 0; i < 600; ++i) {
      make_body(b, p, clump_positions(Vec3(0.003 * i, 0.0, 0.0)), clump_radii(),
                Vec3(0.01 * i, 0.0, 0.0), Vec3(100.0 + i, -50.0, 30.0 * i));
    }
    const auto forces = [](ParticleStore& q) {
      for (std::size_t k = 0; k < q.size(); ++k) {
        q.force[k] = q.mass[k] * Vec3(0.0, 0.0, -9.81) + Vec3(1e-7 * std::sin(k), 0.0, 0.0);
        q.torque[k] = Vec3(0.0, 1e-11 * std::cos(k), 0.0);
      }
    };
    forces(p);
    bodies::gather_forces(b, p);
    for (int n = 0; n < 200; ++n) step(b, p, kDt, forces);
    return p.position;
  };
  const std::vector<Vec3> one = run(1);
  const std::vector<Vec3> four = run(4);
#ifdef _OPENMP
  omp_set_num_threads(default_threads);
#endif
  EXPECT_EQ(one, four);
}

}  // namespace
