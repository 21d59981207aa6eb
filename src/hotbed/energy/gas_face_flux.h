#pragma once
// The gas solver's volume fluxes through the faces of the staggered grid, written out for the
// scalar transport of the gas energy (gas_energy_solver.h). They must be the fluxes the gas
// solver's continuity holds for (gas/gas_solver.h, step 3):
//
//   ε_c  = max(ε_c,deposited, ε_floor)                clamped cell voidage (below only) [-]
//   ε_f  = ½ (ε_a + ε_b)                              a, b the cells beside the face; at the
//                                                     walls, the inlet and the outlet
//                                                     a = b, the one cell inside
//   F_f  = ε_f u_f A_f                                x-faces, A_x = dz · dy  [m³/s]
//   F_f  = ε_f v_f A_f                                y-faces, A_y = dx · dz  [m³/s]
//   F_f  = ε_f w_f A_f                                z-faces, A_z = dx · dy  [m³/s]
//
// positive along +x, +y and +z (v = 0 on every y-face of a grid one cell thick). After a gas step
// on the same field (ε = voidage, ε_old = voidage_old, u, w of that step) every cell satisfies, to
// the pressure solve's round-off,
//
//   Σ_f F_f·n_f + (ε_c^{n+1} − ε_c^n) V_c/Δt = 0.
//
// This replicates GasSolver::face_coefficients() operation for operation (the same max, the
// same mean), so the face voidages are bit-identical to the solver's; tests/unit/
// energy_gas_solver.cpp checks the continuity with these fluxes after real gas steps. A change
// of the face voidage in the gas solver must be made here too.

#include <algorithm>
#include <vector>

#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_grid.h"

namespace hotbed::energy {

using gas::solver_voidage;

/// Face voidage and volume flux of every face of a grid.
struct FaceFluxes {
  std::vector<double> eps_x;  ///< ε_f on the x-faces [-]
  std::vector<double> eps_y;  ///< ε_f on the y-faces [-]
  std::vector<double> eps_z;  ///< ε_f on the z-faces [-]
  std::vector<double> x;      ///< F_f = ε_f u_f A_x on the x-faces, along +x [m³/s]
  std::vector<double> y;      ///< F_f = ε_f v_f A_y on the y-faces, along +y [m³/s]
  std::vector<double> z;      ///< F_f = ε_f w_f A_z on the z-faces, along +z [m³/s]

  /// Sized for the faces of `g`.
  void resize(const gas::GasGrid& g);
};

/// Fills `out` (resized to the grid's faces) with ε_f and F_f of `field`, with the clamp
/// `voidage_floor` [-]. `field` must be sized for its grid (u, v, w, voidage).
void gas_face_fluxes(const gas::GasField& field, double voidage_floor, FaceFluxes& out);

/// Σ_f F_f·n_f + (ε_c − ε_c,old) V_c/Δt per cell [m³/s] (clamped ε from voidage and
/// voidage_old), the discrete continuity residual of a gas step of `dt` [s].
std::vector<double> continuity_residual(const gas::GasField& field, double voidage_floor,
                                        double dt);

}  // namespace hotbed::energy
