#pragma once
// Cloud-in-cell (trilinear) transfer between particles and the gas grid (PHYSICS.md §3;
// Hockney & Eastwood 1988, §5-3, "CIC" weighting).
//
// Deposition onto cell centres x_i = (i+½) dx, y_j = (j+½) dy, z_k = (k+½) dz. For a point x:
//   s = x/dx − ½,  i0 = ⌊s⌋,  f = s − i0;   weights (1−f) at i0, f at i0+1   (same in y, z)
//   the cells (i0|i0+1, j0|j0+1, k0|k0+1) get the products of the 1-D weights: the kernel is a
//   cube of one cell's size centred on the sphere, so its support is two cells wide in each
//   direction and a sphere's volume reaches the cells within one cell of its centre. A grid
//   one cell thick (ny = 1) has the y weight 1 on its one layer: four cells, bilinear in x–z.
// Near the walls, the distributor and the top, a neighbour i0 = −1 or i0+1 = nx (j, k alike)
// would lie outside the domain: its weight folds back onto the boundary cell (the index is
// clamped), so the weights always sum to 1 and the deposited volume is conserved. A point
// outside the domain is first clamped onto its boundary (a NaN coordinate goes to the far
// boundary; std::fmin/fmax semantics), so every index is valid.
//
// Voidage:   ε_c = max(0, 1 − Σ_p w_pc V_p / V_c),  V_p = 4/3 π r_p³ [m³],  V_c = dx dy dz
//   [m³]; members of agglomerates are deposited as their own spheres. ε may fall below 0.3 in
//   an overpacked cell (the gas solver clamps to its floor) but never below 0. A sphere's
//   volume is a fraction (π/6)(d/h)³ of a cube of side h: the case validator refuses a grid
//   more than one cell thick whose cells are under 1.5 sphere diameters (params/validate.cpp),
//   where one sphere would fill over 15 % of a cell.
// A sphere whose centre is above the outlet (z > height) has left the gas: it deposits nothing,
// and the couplings give it no drag and no heat exchange (sim/elutriation.h removes it).
//
// Interpolation to a point uses the same weights: φ(x) = Σ_j w_j φ_cj. It is exact for a
// field linear in x, y and z between the outermost cell centres, constant beyond them.
//
// Gas velocity at a point: trilinear from the staggered faces, u from the x-faces
// (i dx, (j+½) dy, (k+½) dz), v from the y-faces and w from the z-faces alike; the wall and
// inlet/outlet faces are part of the data (u = 0 at no-slip side walls). Across the directions
// in which a face family is offset by half a cell the weights fold as for cell centres.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hotbed/core/constants.h"
#include "hotbed/core/open_top.h"
#include "hotbed/core/vec3.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_grid.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::coupling {

/// The cells a point deposits into (the first `count`: 4 on a grid one cell thick, else 8;
/// indices may repeat near the boundaries) and their weights [-], which sum to 1.
struct CellWeights {
  std::array<std::int32_t, 8> cell;
  std::array<double, 8> weight;
  int count = 4;
};

/// 1-D linear weights: node j0 gets 1 − f, node j1 gets f (j1 = j0 where a neighbour folded).
struct LinearWeights1D {
  int j0;
  int j1;
  double f;  ///< weight of j1 [-]
};

/// 1-D weights of `coordinate` [m], clamped to [0, length], onto nodes at (j + offset) h,
/// j = 0…n−1: offset ½ and n = cells for cell centres, offset 0 and n = cells + 1 for faces.
/// A neighbour outside 0…n−1 folds onto the end node.
inline LinearWeights1D linear_weights_1d(double coordinate, double h, int n, double offset,
                                         double length) {
  const double c = std::fmax(0.0, std::fmin(coordinate, length));
  const double s = c / h - offset;
  int j0 = static_cast<int>(std::floor(s));
  double f = s - j0;
  if (j0 < 0) {  // below the first node: all weight on node 0
    j0 = 0;
    f = 0.0;
  }
  if (j0 >= n - 1) {  // beyond the last node: all weight on node n−1
    j0 = n - 1;
    f = 0.0;
  }
  const int j1 = (j0 + 1 < n) ? j0 + 1 : j0;
  return {j0, j1, f};
}

/// True when height z [m] lies above the grid's outlet, outside the gas.
inline bool above_gas(const gas::GasGrid& g, double z) { return above_outlet(z, g.height); }

/// CIC weights of the point `x` [m] onto the cell centres of `g` (y unused one cell thick).
CellWeights deposit_weights(const gas::GasGrid& g, const Vec3& x);

/// Σ_p w_pc q(r_p) per cell (the grid's cell order) over the spheres of `p` below the outlet,
/// q = `per_sphere(radius)`: a volume for the slab voidage, an area for the monolayer's.
/// Summed in store order, so the result does not depend on threads.
template <typename PerSphere>
std::vector<double> deposit_per_cell(const gas::GasGrid& g, const particles::ParticleStore& p,
                                     PerSphere per_sphere) {
  std::vector<double> sum(g.cells(), 0.0);
  for (std::size_t n = 0; n < p.size(); ++n) {
    if (above_gas(g, p.position[n].z())) continue;
    const double q = per_sphere(p.radius[n]);
    const CellWeights c = deposit_weights(g, p.position[n]);
    for (int j = 0; j < c.count; ++j) sum[static_cast<std::size_t>(c.cell[j])] += c.weight[j] * q;
  }
  return sum;
}

/// ε per cell from the spheres of `p` below the outlet (resized to g.cells()); ε ≥ 0.
void deposit_voidage(const gas::GasGrid& g, const particles::ParticleStore& p,
                     std::vector<double>& voidage);

/// Trilinear value at `x` [m] of a cell-centred field (g.cells() values).
double interpolate_cell_field(const gas::GasGrid& g, const std::vector<double>& cell_values,
                              const Vec3& x);

/// Interstitial gas velocity (u, v, w) [m/s] at `x` [m], trilinear from the staggered faces
/// of `f` (u on x-faces, v on y-faces, w on z-faces; v = 0 one cell thick); the point is
/// clamped into the domain.
Vec3 interpolate_gas_velocity(const gas::GasField& f, const Vec3& x);

/// Volume of a sphere of radius r [m]: 4/3 π r³ [m³].
inline double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

}  // namespace hotbed::coupling
