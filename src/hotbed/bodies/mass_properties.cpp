#include "hotbed/bodies/mass_properties.h"

#include <Eigen/Eigenvalues>

namespace hotbed::bodies {

Mat3 inertia_tensor(std::span<const Vec3> positions, std::span<const double> masses,
                    std::span<const double> radii, const Vec3& center) {
  Mat3 inertia = Mat3::Zero();
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const Vec3 d = positions[k] - center;
    const double m = masses[k];
    const double own = kSphereInertia * m * radii[k] * radii[k];
    inertia += (own + m * d.squaredNorm()) * Mat3::Identity() - m * d * d.transpose();
  }
  return inertia;
}

MassProperties compute_mass_properties(std::span<const Vec3> positions,
                                       std::span<const double> masses,
                                       std::span<const double> radii) {
  MassProperties props;
  Vec3 moment = Vec3::Zero();
  for (std::size_t k = 0; k < positions.size(); ++k) {
    props.mass += masses[k];
    moment += masses[k] * positions[k];
  }
  props.center = moment / props.mass;
  props.inertia = inertia_tensor(positions, masses, radii, props.center);

  const Eigen::SelfAdjointEigenSolver<Mat3> solver(props.inertia);
  Mat3 axes = solver.eigenvectors();
  // An orthonormal eigenbasis may come out left-handed; flipping one axis keeps it principal.
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  props.principal_moments = solver.eigenvalues();
  props.orientation = Quat(axes).normalized();

  // Offsets from the normalised quaternion's own matrix, so x_c + R(q) b_k reproduces x_k.
  const Mat3 rotation_t = props.orientation.toRotationMatrix().transpose();
  props.offsets.resize(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    props.offsets[k] = rotation_t * (positions[k] - props.center);
  }
  return props;
}

MassProperties compute_mass_properties(const particles::ParticleStore& particles,
                                       std::span<const std::int32_t> members) {
  std::vector<Vec3> positions;
  std::vector<double> masses;
  std::vector<double> radii;
  positions.reserve(members.size());
  masses.reserve(members.size());
  radii.reserve(members.size());
  for (const std::int32_t k : members) {
    positions.push_back(particles.position[k]);
    masses.push_back(particles.mass[k]);
    radii.push_back(particles.radius[k]);
  }
  return compute_mass_properties(positions, masses, radii);
}

}  // namespace hotbed::bodies
