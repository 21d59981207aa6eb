#include "hotbed/coupling/voidage_deposition.h"

namespace hotbed::coupling {

namespace {

/// Bilinear combination of two 1-D weight sets on a node array with row stride `stride`.
double bilinear(const std::vector<double>& values, const LinearWeights1D& a,
                const LinearWeights1D& b, int stride) {
  const auto at = [&](int i, int k) { return values[static_cast<std::size_t>(i + stride * k)]; };
  const double lower = (1.0 - a.f) * at(a.j0, b.j0) + a.f * at(a.j1, b.j0);
  const double upper = (1.0 - a.f) * at(a.j0, b.j1) + a.f * at(a.j1, b.j1);
  return (1.0 - b.f) * lower + b.f * upper;
}

/// Trilinear combination of three 1-D weight sets on a node array of `nx` × `ny` × … nodes
/// (x fastest): bilinear in x–z on the two y-planes, then linear in y.
double trilinear(const std::vector<double>& values, const LinearWeights1D& a,
                 const LinearWeights1D& b, const LinearWeights1D& c, int nx, int ny) {
  const auto at = [&](int i, int j, int k) {
    return values[static_cast<std::size_t>(i + nx * (j + ny * k))];
  };
  const auto plane = [&](int j) {
    const double lower = (1.0 - a.f) * at(a.j0, j, c.j0) + a.f * at(a.j1, j, c.j0);
    const double upper = (1.0 - a.f) * at(a.j0, j, c.j1) + a.f * at(a.j1, j, c.j1);
    return (1.0 - c.f) * lower + c.f * upper;
  };
  return (1.0 - b.f) * plane(b.j0) + b.f * plane(b.j1);
}

}  // namespace

CellWeights deposit_weights(const gas::GasGrid& g, const Vec3& x) {
  const LinearWeights1D wx = linear_weights_1d(x.x(), g.dx(), g.nx, 0.5, g.width);
  const LinearWeights1D wz = linear_weights_1d(x.z(), g.dz(), g.nz, 0.5, g.height);
  const auto cell = [&](int i, int j, int k) { return static_cast<std::int32_t>(g.cell(i, j, k)); };
  CellWeights c;
  if (!g.three_d()) {
    c.count = 4;
    c.cell = {cell(wx.j0, 0, wz.j0), cell(wx.j1, 0, wz.j0), cell(wx.j0, 0, wz.j1),
              cell(wx.j1, 0, wz.j1)};
    c.weight = {(1.0 - wx.f) * (1.0 - wz.f), wx.f * (1.0 - wz.f), (1.0 - wx.f) * wz.f, wx.f * wz.f};
    return c;
  }
  const LinearWeights1D wy = linear_weights_1d(x.y(), g.dy(), g.ny, 0.5, g.thickness);
  c.count = 8;
  for (int n = 0; n < 8; ++n) {
    const bool hi_x = (n & 1) != 0, hi_z = (n & 2) != 0, hi_y = (n & 4) != 0;
    c.cell[n] = cell(hi_x ? wx.j1 : wx.j0, hi_y ? wy.j1 : wy.j0, hi_z ? wz.j1 : wz.j0);
    c.weight[n] =
        (hi_x ? wx.f : 1.0 - wx.f) * (hi_z ? wz.f : 1.0 - wz.f) * (hi_y ? wy.f : 1.0 - wy.f);
  }
  return c;
}

void deposit_voidage(const gas::GasGrid& g, const particles::ParticleStore& p,
                     std::vector<double>& voidage) {
  // Solid volume per cell first, then ε = 1 − V_s/V_c.
  const std::vector<double> solid = deposit_per_cell(g, p, sphere_volume);
  const double vc = g.cell_volume();
  voidage.assign(g.cells(), 1.0);
  for (std::size_t c = 0; c < g.cells(); ++c) voidage[c] = std::fmax(0.0, 1.0 - solid[c] / vc);
}

double interpolate_cell_field(const gas::GasGrid& g, const std::vector<double>& cell_values,
                              const Vec3& x) {
  const CellWeights c = deposit_weights(g, x);
  double value = 0.0;
  for (int j = 0; j < c.count; ++j)
    value += c.weight[j] * cell_values[static_cast<std::size_t>(c.cell[j])];
  return value;
}

Vec3 interpolate_gas_velocity(const gas::GasField& f, const Vec3& x) {
  const gas::GasGrid& g = f.grid;
  // u on x-faces (i dx, ·, (k+½) dz): nx+1 nodes in x, nz in z.
  const LinearWeights1D ux = linear_weights_1d(x.x(), g.dx(), g.nx + 1, 0.0, g.width);
  const LinearWeights1D uz = linear_weights_1d(x.z(), g.dz(), g.nz, 0.5, g.height);
  // w on z-faces ((i+½) dx, ·, k dz): nx nodes in x, nz+1 in z.
  const LinearWeights1D wx = linear_weights_1d(x.x(), g.dx(), g.nx, 0.5, g.width);
  const LinearWeights1D wz = linear_weights_1d(x.z(), g.dz(), g.nz + 1, 0.0, g.height);
  if (!g.three_d()) return {bilinear(f.u, ux, uz, g.nx + 1), 0.0, bilinear(f.w, wx, wz, g.nx)};
  // y: cell-centred for u and w, face-centred (ny+1 nodes) for v.
  const LinearWeights1D cy = linear_weights_1d(x.y(), g.dy(), g.ny, 0.5, g.thickness);
  const LinearWeights1D vy = linear_weights_1d(x.y(), g.dy(), g.ny + 1, 0.0, g.thickness);
  const LinearWeights1D vz = linear_weights_1d(x.z(), g.dz(), g.nz, 0.5, g.height);
  return {trilinear(f.u, ux, cy, uz, g.nx + 1, g.ny), trilinear(f.v, wx, vy, vz, g.nx, g.ny + 1),
          trilinear(f.w, wx, cy, wz, g.nx, g.ny)};
}

}  // namespace hotbed::coupling
