#include "hotbed/energy/gas_face_flux.h"

#include <cstddef>

namespace hotbed::energy {

void FaceFluxes::resize(const gas::GasGrid& g) {
  eps_x.resize(g.x_faces());
  eps_y.resize(g.y_faces());
  eps_z.resize(g.z_faces());
  x.resize(g.x_faces());
  y.resize(g.y_faces());
  z.resize(g.z_faces());
}

void gas_face_fluxes(const gas::GasField& f, double voidage_floor, FaceFluxes& out) {
  const gas::GasGrid& g = f.grid;
  out.resize(g);
  const auto eps = [&](std::size_t c) { return solver_voidage(f.voidage[c], voidage_floor); };
  const double area_x = g.dz() * g.dy(), area_y = g.dx() * g.dz(), area_z = g.dx() * g.dy();
  for (int k = 0; k < g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i <= g.nx; ++i) {
        const auto [a, b] = g.x_face_cells(i, j, k);
        const std::size_t fu = g.x_face(i, j, k);
        out.eps_x[fu] = 0.5 * (eps(a) + eps(b));
        out.x[fu] = out.eps_x[fu] * f.u[fu] * area_x;
      }
    }
    for (int j = 0; j <= g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const auto [a, b] = g.y_face_cells(i, j, k);
        const std::size_t fv = g.y_face(i, j, k);
        out.eps_y[fv] = 0.5 * (eps(a) + eps(b));
        out.y[fv] = out.eps_y[fv] * f.v[fv] * area_y;
      }
    }
  }
  for (int k = 0; k <= g.nz; ++k) {
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const auto [a, b] = g.z_face_cells(i, j, k);
        const std::size_t fw = g.z_face(i, j, k);
        out.eps_z[fw] = 0.5 * (eps(a) + eps(b));
        out.z[fw] = out.eps_z[fw] * f.w[fw] * area_z;
      }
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
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.cell(i, j, k);
        r[c] = flux.x[g.x_face(i + 1, j, k)] - flux.x[g.x_face(i, j, k)] +
               flux.y[g.y_face(i, j + 1, k)] - flux.y[g.y_face(i, j, k)] +
               flux.z[g.z_face(i, j, k + 1)] - flux.z[g.z_face(i, j, k)] +
               (solver_voidage(f.voidage[c], voidage_floor) -
                solver_voidage(f.voidage_old[c], voidage_floor)) *
                   volume_rate;
      }
    }
  }
  return r;
}

}  // namespace hotbed::energy
