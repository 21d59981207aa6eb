#pragma once
// Vectors and small matrices used across the engine (Eigen fixed-size types, SI units).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hotbed {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// y += a x, component by component (what Eigen's y += a * x computes), always inlined: the
/// integration loops call it per sphere, and an out-of-line call there costs a tenth of a step.
[[gnu::always_inline]] inline void add_scaled(Vec3& y, double a, const Vec3& x) {
  y[0] += a * x[0];
  y[1] += a * x[1];
  y[2] += a * x[2];
}

}  // namespace hotbed
