#pragma once
// A 2-vector of two plain doubles with the part of Eigen's Vector2d interface that the
// tangential sub-models use (tangential_history.h, tangential_mindlin.h): the two tangential
// components of a sphere–plane contact. As PlainVec3 for the sphere pairs, its temporaries live
// in registers, so a loop over spheres against one plane is if-converted and vectorised; each
// operation is the same IEEE operation in the same order as Eigen's, so both give the same bits.

namespace hotbed::contact {

struct PlainVec2 {
  static constexpr int RowsAtCompileTime = 2;  ///< as Eigen's: unit() multiplies by 1/|s|
  double x, y;

  double squaredNorm() const { return x * x + y * y; }
  PlainVec2& operator+=(const PlainVec2& b) {
    x += b.x;
    y += b.y;
    return *this;
  }
  PlainVec2& operator-=(const PlainVec2& b) {
    x -= b.x;
    y -= b.y;
    return *this;
  }
  PlainVec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
};

inline PlainVec2 operator+(const PlainVec2& a, const PlainVec2& b) {
  return {a.x + b.x, a.y + b.y};
}
inline PlainVec2 operator-(const PlainVec2& a, const PlainVec2& b) {
  return {a.x - b.x, a.y - b.y};
}
inline PlainVec2 operator*(double s, const PlainVec2& a) { return {s * a.x, s * a.y}; }
inline PlainVec2 operator*(const PlainVec2& a, double s) { return {a.x * s, a.y * s}; }

}  // namespace hotbed::contact
