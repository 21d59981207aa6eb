#pragma once
// A 3-vector of three plain doubles with the part of Eigen's Vector3d interface that the
// contact kernels use (dot, cross, squaredNorm, arithmetic). The kernels are templates over
// the vector type: the scalar loops pass Vec3, the batched loops (sim/pair_batch.h) pass
// PlainVec3, whose temporaries live in registers, so GCC if-converts and vectorises a loop over
// a batch of contacts (Eigen's expression temporaries stop it). Each operation is the same IEEE
// operation in the same order as Eigen's for a Vector3d, so both give the same bits.

#include "hotbed/core/vec3.h"

namespace hotbed::contact {

struct PlainVec3 {
  static constexpr int RowsAtCompileTime = 3;  ///< as Eigen's, for kernels that ask
  double x, y, z;

  static PlainVec3 from(const Vec3& v) { return {v[0], v[1], v[2]}; }
  double operator[](int k) const { return k == 0 ? x : (k == 1 ? y : z); }
  double dot(const PlainVec3& b) const { return x * b.x + y * b.y + z * b.z; }
  double squaredNorm() const { return x * x + y * y + z * z; }
  PlainVec3 cross(const PlainVec3& b) const {
    return {y * b.z - z * b.y, z * b.x - x * b.z, x * b.y - y * b.x};
  }
  PlainVec3& operator+=(const PlainVec3& b) {
    x += b.x;
    y += b.y;
    z += b.z;
    return *this;
  }
  PlainVec3& operator-=(const PlainVec3& b) {
    x -= b.x;
    y -= b.y;
    z -= b.z;
    return *this;
  }
  PlainVec3& operator*=(double s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

inline PlainVec3 operator+(const PlainVec3& a, const PlainVec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline PlainVec3 operator-(const PlainVec3& a, const PlainVec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline PlainVec3 operator-(const PlainVec3& a) { return {-a.x, -a.y, -a.z}; }
inline PlainVec3 operator*(double s, const PlainVec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline PlainVec3 operator*(const PlainVec3& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline PlainVec3 operator/(const PlainVec3& a, double s) { return {a.x / s, a.y / s, a.z / s}; }

}  // namespace hotbed::contact
