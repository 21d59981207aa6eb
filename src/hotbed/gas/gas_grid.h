#pragma once
// The 2-D staggered grid of the gas phase (PHYSICS.md §3): nx × nz cells in the x–z plane, one
// cell through the bed thickness in y.
//
//   cell (i, k), i = 0…nx−1, k = 0…nz−1: centre ((i+½) dx, (k+½) dz), index i + nx k
//   x-face (i, k), i = 0…nx:   at x = i dx,  carries u [m/s], index i + (nx+1) k
//   z-face (i, k), k = 0…nz:   at z = k dz,  carries w [m/s], index i + nx k
//   dx = width/nx, dz = height/nz, depth = thickness [m]; cell volume dx dz depth [m³]
//
// Faces i = 0 and i = nx are the side walls, z-face k = 0 the distributor (inlet) and
// k = nz the outlet.

#include <algorithm>
#include <cstddef>
#include <utility>

#include "hotbed/params/case_params.h"

namespace hotbed::gas {

struct GasGrid {
  int nx = 20;
  int nz = 80;
  double width = 0.06;      ///< x [m]
  double height = 0.24;     ///< z [m]
  double thickness = 1e-3;  ///< y [m]

  double dx() const { return width / nx; }
  double dz() const { return height / nz; }
  double cell_volume() const { return dx() * dz() * thickness; }
  std::size_t cells() const { return static_cast<std::size_t>(nx) * nz; }
  std::size_t x_faces() const { return static_cast<std::size_t>(nx + 1) * nz; }
  std::size_t z_faces() const { return static_cast<std::size_t>(nx) * (nz + 1); }

  std::size_t cell(int i, int k) const { return static_cast<std::size_t>(i + nx * k); }
  std::size_t x_face(int i, int k) const { return static_cast<std::size_t>(i + (nx + 1) * k); }
  std::size_t z_face(int i, int k) const { return static_cast<std::size_t>(i + nx * k); }

  /// The cells on either side of x-face (i, k) and of z-face (i, k); a boundary face has its one
  /// cell twice. A face value of a cell field is the mean of the two.
  std::pair<std::size_t, std::size_t> x_face_cells(int i, int k) const {
    return {cell(std::max(i - 1, 0), k), cell(std::min(i, nx - 1), k)};
  }
  std::pair<std::size_t, std::size_t> z_face_cells(int i, int k) const {
    return {cell(i, std::max(k - 1, 0)), cell(i, std::min(k, nz - 1))};
  }

  double cell_x(int i) const { return (i + 0.5) * dx(); }
  double cell_z(int k) const { return (k + 0.5) * dz(); }

  /// The case's grid: gas.cells_x × gas.cells_z over the bed's width, height and thickness.
  static GasGrid of(const params::CaseParams& p) {
    return GasGrid{p.gas.cells_x, p.gas.cells_z, p.geometry.width, p.geometry.height,
                   p.geometry.thickness};
  }

  bool operator==(const GasGrid&) const = default;
};

}  // namespace hotbed::gas
