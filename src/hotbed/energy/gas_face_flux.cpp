#include "hotbed/energy/gas_face_flux.h"

#include <cstddef>

namespace hotbed::energy {

void gas_face_fluxes(const gas::GasField& f, double voidage_floor, FaceFluxes& out) {
  const gas::GasGrid& g = f.grid;
  out.eps_x.resize(g.x_faces());
  out.eps_z.resize(g.z_faces());
  out.x.resize(g.x_faces());
  out.z.resize(g.z_faces());
  const auto eps = [&](std::size_t c) { return solver_voidage(f.voidage[c], voidage_floor); };
  const double area_x = g.dz() * g.thickness, area_z = g.dx() * g.thickness;
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i <= g.nx; ++i) {
      const auto [a, b] = g.x_face_cells(i, k);
      const std::size_t fu = g.x_face(i, k);
      out.eps_x[fu] = 0.5 * (eps(a) + eps(b));
      out.x[fu] = out.eps_x[fu] * f.u[fu] * area_x;
    }
  }
  for (int k = 0; k <= g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i) {
      const auto [a, b] = g.z_face_cells(i, k);
      const std::size_t fw = g.z_face(i, k);
      out.eps_z[fw] = 0.5 * (eps(a) + eps(b));
      out.z[fw] = out.eps_z[fw] * f.w[fw] * area_z;
    }
  }
}

std::vector<double> continuity_residual(const gas::GasField& f, double voidage_floor, double dt) {
  const gas::GasGrid& g = f.grid;
  FaceFluxes flux;
  gas_face_fluxes(f, voidage_floor, flux);
  std::vector<double> r(g.cells());
  const double volume_rate = g.cell_volume() / dt;
  for (int k = 0; k < g.nz; ++k) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t c = g.cell(i, k);
      r[c] = flux.x[g.x_face(i + 1, k)] - flux.x[g.x_face(i, k)] + flux.z[g.z_face(i, k + 1)] -
             flux.z[g.z_face(i, k)] +
             (solver_voidage(f.voidage[c], voidage_floor) -
              solver_voidage(f.voidage_old[c], voidage_floor)) *
                 volume_rate;
    }
  }
  return r;
}

}  // namespace hotbed::energy
