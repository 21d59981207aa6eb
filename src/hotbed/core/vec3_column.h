#pragma once
// A column of 3-vectors stored as three component arrays x, y, z (structure of arrays, the
// layout of Cabana's and DEM-Engine's particle data), each aligned to 64 bytes. The kernels
// loop over one component with aligned vector loads, or gather one component by sphere index;
// the rest of the engine keeps reading and writing whole vectors through the same names:
//
//   Vec3 x = p.position[i];        a copy of the element
//   p.position[i] = x;             writes the three components
//   p.velocity[i] += dv;           and +=, −=, component access p.force[i].z() = 0, [k]
//
// A non-const element is a Ref proxy (it converts to Vec3); a const one a Vec3 value.

#include <cstddef>
#include <new>
#include <span>
#include <vector>

#include "hotbed/core/vec3.h"

namespace hotbed {

/// Allocates on 64-byte boundaries (one cache line, one AVX-512 register).
template <typename T>
struct CacheLineAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlignment{64};
  CacheLineAllocator() = default;
  template <typename U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlignment); }
  template <typename U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
};

/// One aligned component array.
using Column = std::vector<double, CacheLineAllocator<double>>;

class Vec3Column {
 public:
  /// A writable element: three component references.
  class Ref {
   public:
    Ref(Vec3Column& c, std::size_t i) : c_(c), i_(i) {}
    operator Vec3() const { return value(); }
    Vec3 value() const { return {c_.x[i_], c_.y[i_], c_.z[i_]}; }
    Ref& operator=(const Vec3& v) {
      c_.x[i_] = v[0];
      c_.y[i_] = v[1];
      c_.z[i_] = v[2];
      return *this;
    }
    Ref& operator=(const Ref& r) { return *this = r.value(); }
    Ref& operator+=(const Vec3& v) {
      c_.x[i_] += v[0];
      c_.y[i_] += v[1];
      c_.z[i_] += v[2];
      return *this;
    }
    Ref& operator-=(const Vec3& v) {
      c_.x[i_] -= v[0];
      c_.y[i_] -= v[1];
      c_.z[i_] -= v[2];
      return *this;
    }
    double& operator[](int k) const { return k == 0 ? c_.x[i_] : (k == 1 ? c_.y[i_] : c_.z[i_]); }
    double& x() const { return c_.x[i_]; }
    double& y() const { return c_.y[i_]; }
    double& z() const { return c_.z[i_]; }
    double squaredNorm() const { return value().squaredNorm(); }
    double norm() const { return value().norm(); }
    double dot(const Vec3& v) const { return value().dot(v); }
    void setZero() const { c_.x[i_] = c_.y[i_] = c_.z[i_] = 0.0; }

   private:
    Vec3Column& c_;
    std::size_t i_;
  };

  /// Reads the elements in order, as Vec3 values.
  class ConstIterator {
   public:
    using value_type = Vec3;
    using difference_type = std::ptrdiff_t;
    ConstIterator(const Vec3Column& c, std::size_t i) : c_(&c), i_(i) {}
    Vec3 operator*() const { return (*c_)[i_]; }
    ConstIterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator==(const ConstIterator& o) const { return i_ == o.i_; }

   private:
    const Vec3Column* c_;
    std::size_t i_;
  };

  Column x, y, z;

  Vec3 operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }
  Ref operator[](std::size_t i) { return {*this, i}; }

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }
  /// Resizes every component; new elements are `v`.
  void resize(std::size_t n, const Vec3& v = Vec3::Zero()) {
    x.resize(n, v[0]);
    y.resize(n, v[1]);
    z.resize(n, v[2]);
  }
  void assign(std::size_t n, const Vec3& v) {
    x.assign(n, v[0]);
    y.assign(n, v[1]);
    z.assign(n, v[2]);
  }
  void push_back(const Vec3& v) {
    x.push_back(v[0]);
    y.push_back(v[1]);
    z.push_back(v[2]);
  }
  void clear() {
    x.clear();
    y.clear();
    z.clear();
  }
  /// Component k (0: x, 1: y, 2: z).
  double* component(int k) { return k == 0 ? x.data() : (k == 1 ? y.data() : z.data()); }
  const double* component(int k) const {
    return k == 0 ? x.data() : (k == 1 ? y.data() : z.data());
  }

  ConstIterator begin() const { return {*this, 0}; }
  ConstIterator end() const { return {*this, size()}; }

  /// The elements as whole vectors, and back (files, checkpoints, tests).
  std::vector<Vec3> to_vectors() const {
    std::vector<Vec3> v(size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = (*this)[i];
    return v;
  }
  operator std::vector<Vec3>() const { return to_vectors(); }
  bool operator==(const Vec3Column& o) const { return x == o.x && y == o.y && z == o.z; }
  void assign(std::span<const Vec3> v) {
    resize(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) (*this)[i] = v[i];
  }
};

// Arithmetic with an element reads it as a Vec3.
inline Vec3 operator-(const Vec3Column::Ref& a, const Vec3& b) { return a.value() - b; }
inline Vec3 operator-(const Vec3& a, const Vec3Column::Ref& b) { return a - b.value(); }
inline Vec3 operator-(const Vec3Column::Ref& a, const Vec3Column::Ref& b) {
  return a.value() - b.value();
}
inline Vec3 operator+(const Vec3Column::Ref& a, const Vec3& b) { return a.value() + b; }
inline Vec3 operator+(const Vec3& a, const Vec3Column::Ref& b) { return a + b.value(); }
inline Vec3 operator*(double s, const Vec3Column::Ref& a) { return s * a.value(); }

template <typename Derived>
bool operator==(const Vec3Column::Ref& a, const Eigen::MatrixBase<Derived>& b) {
  return a.value() == b;
}
template <typename Derived>
bool operator==(const Eigen::MatrixBase<Derived>& a, const Vec3Column::Ref& b) {
  return a == b.value();
}
inline bool operator==(const Vec3Column::Ref& a, const Vec3Column::Ref& b) {
  return a.value() == b.value();
}

/// y += a x for an element (as add_scaled of vec3.h).
[[gnu::always_inline]] inline void add_scaled(const Vec3Column::Ref& y, double a, const Vec3& x) {
  y.x() += a * x[0];
  y.y() += a * x[1];
  y.z() += a * x[2];
}

}  // namespace hotbed
