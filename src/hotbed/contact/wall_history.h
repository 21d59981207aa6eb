#pragma once
// The contact history of every sphere against each wall slot (walls.h): the tangential
// displacement δt [m] (or the stored elastic force [N] for "mindlin") and whether the sphere
// touches the wall. One column per slot, sphere by sphere (core/vec3_column.h), so a pass of
// one wall over all spheres (sim/plate_walls.h) reads its history with vector loads. Files
// keep the sphere-major layout of before: entry i · kWallSlots + slot.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hotbed/contact/walls.h"
#include "hotbed/core/vec3.h"
#include "hotbed/core/vec3_column.h"

namespace hotbed::contact {

struct WallHistory {
  std::array<Vec3Column, kWallSlots> shear;
  std::array<std::vector<std::uint8_t>, kWallSlots> touching;

  std::size_t spheres() const { return touching[0].size(); }

  /// n spheres, none touching.
  void reset(std::size_t n) {
    for (int w = 0; w < kWallSlots; ++w) {
      shear[w].assign(n, Vec3::Zero());
      touching[w].assign(n, 0);
    }
  }

  /// Erases the history of sphere i against slot w (the contact opened).
  void clear(int w, std::size_t i) {
    shear[w][i] = Vec3::Zero();
    touching[w][i] = 0;
  }

  /// Sphere–wall contacts now.
  std::int64_t contacts() const {
    std::int64_t n = 0;
    for (const auto& slot : touching)
      for (std::uint8_t t : slot) n += t;
    return n;
  }

  /// Moves the history with a reordering of the spheres: new sphere k takes the history of old
  /// sphere old_of_new[k]; spheres not listed lose theirs.
  void reorder(std::span<const std::int32_t> old_of_new) {
    for (int w = 0; w < kWallSlots; ++w) {
      Vec3Column moved;
      std::vector<std::uint8_t> moved_touching(old_of_new.size());
      moved.resize(old_of_new.size());
      for (std::size_t k = 0; k < old_of_new.size(); ++k) {
        moved[k] = shear[w][static_cast<std::size_t>(old_of_new[k])];
        moved_touching[k] = touching[w][static_cast<std::size_t>(old_of_new[k])];
      }
      shear[w] = std::move(moved);
      touching[w] = std::move(moved_touching);
    }
  }

  /// Sphere-major copies (entry i · kWallSlots + w), as files store them.
  std::vector<Vec3> shear_by_sphere() const {
    std::vector<Vec3> out(spheres() * kWallSlots);
    for (std::size_t i = 0; i < spheres(); ++i)
      for (int w = 0; w < kWallSlots; ++w) out[i * kWallSlots + w] = shear[w][i];
    return out;
  }
  std::vector<std::uint8_t> touching_by_sphere() const {
    std::vector<std::uint8_t> out(spheres() * kWallSlots);
    for (std::size_t i = 0; i < spheres(); ++i)
      for (int w = 0; w < kWallSlots; ++w) out[i * kWallSlots + w] = touching[w][i];
    return out;
  }
  /// From sphere-major arrays of equal length, a multiple of kWallSlots.
  void assign_by_sphere(std::span<const Vec3> s, std::span<const std::uint8_t> t) {
    reset(s.size() / kWallSlots);
    for (std::size_t i = 0; i < spheres(); ++i)
      for (int w = 0; w < kWallSlots; ++w) {
        shear[w][i] = s[i * kWallSlots + w];
        touching[w][i] = t[i * kWallSlots + w];
      }
  }
};

}  // namespace hotbed::contact
