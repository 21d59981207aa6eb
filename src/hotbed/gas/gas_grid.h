#pragma once
// The staggered grid of the gas phase (PHYSICS.md §3): nx × ny × nz cells over the bed's
// width (x), thickness (y) and height (z). ny = 1 is the bed one sphere thick: one cell
// through the thickness.
//
//   cell (i, j, k), i < nx, j < ny, k < nz: centre ((i+½) dx, (j+½) dy, (k+½) dz),
//                                           index i + nx (j + ny k)            (x fastest, z
//                                           slowest)
//   x-face (i, j, k), i = 0…nx: at x = i dx, carries u [m/s], index i + (nx+1) (j + ny k)
//   y-face (i, j, k), j = 0…ny: at y = j dy, carries v [m/s], index i + nx (j + (ny+1) k)
//   z-face (i, j, k), k = 0…nz: at z = k dz, carries w [m/s], index i + nx (j + ny k)
//   dx = width/nx, dy = thickness/ny, dz = height/nz; cell volume dx dz dy [m³]
//
// x-faces i = 0 and nx are the side walls, y-faces j = 0 and ny the front and back plates,
// z-face k = 0 the distributor (inlet) and k = nz the outlet. With ny = 1 every index is the
// one of the grid one cell thick (i + nx k), so a bed one sphere thick keeps its layout.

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
  int ny = 1;               ///< cells through the thickness (last, so {nx, nz, …} stays valid)

  double dx() const { return width / nx; }
  double dy() const { return thickness / ny; }
  double dz() const { return height / nz; }
  /// dx dz dy: in this order, so that ny = 1 gives the volume of dx dz thickness to the bit.
  double cell_volume() const { return dx() * dz() * dy(); }
  bool three_d() const { return ny > 1; }
  std::size_t cells() const { return static_cast<std::size_t>(nx) * ny * nz; }
  std::size_t x_faces() const { return static_cast<std::size_t>(nx + 1) * ny * nz; }
  std::size_t y_faces() const { return static_cast<std::size_t>(nx) * (ny + 1) * nz; }
  std::size_t z_faces() const { return static_cast<std::size_t>(nx) * ny * (nz + 1); }
  /// Cells in one horizontal layer k (nx ny).
  std::size_t layer_cells() const { return static_cast<std::size_t>(nx) * ny; }

  std::size_t cell(int i, int j, int k) const {
    return static_cast<std::size_t>(i + nx * (j + ny * k));
  }
  std::size_t x_face(int i, int j, int k) const {
    return static_cast<std::size_t>(i + (nx + 1) * (j + ny * k));
  }
  std::size_t y_face(int i, int j, int k) const {
    return static_cast<std::size_t>(i + nx * (j + (ny + 1) * k));
  }
  std::size_t z_face(int i, int j, int k) const {
    return static_cast<std::size_t>(i + nx * (j + ny * k));
  }

  /// The cells on either side of a face; a boundary face has its one cell twice. A face value
  /// of a cell field is the mean of the two.
  std::pair<std::size_t, std::size_t> x_face_cells(int i, int j, int k) const {
    return {cell(std::max(i - 1, 0), j, k), cell(std::min(i, nx - 1), j, k)};
  }
  std::pair<std::size_t, std::size_t> y_face_cells(int i, int j, int k) const {
    return {cell(i, std::max(j - 1, 0), k), cell(i, std::min(j, ny - 1), k)};
  }
  std::pair<std::size_t, std::size_t> z_face_cells(int i, int j, int k) const {
    return {cell(i, j, std::max(k - 1, 0)), cell(i, j, std::min(k, nz - 1))};
  }

  double cell_x(int i) const { return (i + 0.5) * dx(); }
  double cell_y(int j) const { return (j + 0.5) * dy(); }
  double cell_z(int k) const { return (k + 0.5) * dz(); }

  /// The case's grid: gas.cells_x × gas.cells_y × gas.cells_z over the bed's width, thickness
  /// and height.
  static GasGrid of(const params::CaseParams& p) {
    return GasGrid{p.gas.cells_x,     p.gas.cells_z,        p.geometry.width,
                   p.geometry.height, p.geometry.thickness, p.gas.cells_y};
  }

  bool operator==(const GasGrid&) const = default;
};

}  // namespace hotbed::gas
