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

}  // namespace

CellWeights deposit_weights(const gas::GasGrid& g, double x, double z) {
  const LinearWeights1D wx = linear_weights_1d(x, g.dx(), g.nx, 0.5, g.width);
  const LinearWeights1D wz = linear_weights_1d(z, g.dz(), g.nz, 0.5, g.height);
  const auto cell = [&](int i, int k) { return static_cast<std::int32_t>(g.cell(i, k)); };
  CellWeights c;
  c.cell = {cell(wx.j0, wz.j0), cell(wx.j1, wz.j0), cell(wx.j0, wz.j1), cell(wx.j1, wz.j1)};
  c.weight = {(1.0 - wx.f) * (1.0 - wz.f), wx.f * (1.0 - wz.f), (1.0 - wx.f) * wz.f, wx.f * wz.f};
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
                              double x, double z) {
  const CellWeights c = deposit_weights(g, x, z);
  double value = 0.0;
  for (int j = 0; j < 4; ++j)
    value += c.weight[j] * cell_values[static_cast<std::size_t>(c.cell[j])];
  return value;
}

Vec3 interpolate_gas_velocity(const gas::GasField& f, double x, double z) {
  const gas::GasGrid& g = f.grid;
  // u on x-faces (i dx, (k+½) dz): nx+1 nodes in x, nz in z, stride nx+1.
  const LinearWeights1D ux = linear_weights_1d(x, g.dx(), g.nx + 1, 0.0, g.width);
  const LinearWeights1D uz = linear_weights_1d(z, g.dz(), g.nz, 0.5, g.height);
  // w on z-faces ((i+½) dx, k dz): nx nodes in x, nz+1 in z, stride nx.
  const LinearWeights1D wx = linear_weights_1d(x, g.dx(), g.nx, 0.5, g.width);
  const LinearWeights1D wz = linear_weights_1d(z, g.dz(), g.nz + 1, 0.0, g.height);
  return {bilinear(f.u, ux, uz, g.nx + 1), 0.0, bilinear(f.w, wx, wz, g.nx)};
}

}  // namespace hotbed::coupling
