#pragma once
// Vectors and small matrices used across the engine (Eigen fixed-size types, SI units).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hotbed {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

}  // namespace hotbed
