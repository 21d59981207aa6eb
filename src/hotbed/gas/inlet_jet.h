#pragma once
// A jet through part of the distributor (gas.jet; docs/validation.md §16): the way a single
// bubble is injected into a bed at minimum fluidization. While it is open,
//
//   U_f = U_jet   for the distributor faces whose centres lie in the orifice
//                 |x_f − x_c| ≤ w/2 and, more than one cell thick, |y_f − y_c| ≤ w/2
//   U_f = U_in    for the others (the inlet's, gas/inlet_ramp.h)
//
// [m/s, superficial], open for start ≤ t < start + duration, t the time since gas-on [s]. The
// gas solver sets w = U_f/ε_f on each distributor face, and the gas energy brings U_f A_z T_in
// in through it, so continuity and the heat balance hold face by face as without a jet.

#include <cmath>
#include <cstddef>
#include <vector>

#include "hotbed/gas/gas_grid.h"
#include "hotbed/params/case_params.h"

namespace hotbed::gas {

/// The distributor faces (indices 0 … nx ny − 1, the z-faces of layer k = 0) under the orifice.
inline std::vector<std::size_t> jet_faces(const GasGrid& g, const params::InletJetParams& jet) {
  std::vector<std::size_t> faces;
  if (!jet.enabled) return faces;
  const double half = 0.5 * jet.width;
  for (int j = 0; j < g.ny; ++j) {
    if (g.three_d() && !(std::abs(g.cell_y(j) - jet.y) <= half)) continue;
    for (int i = 0; i < g.nx; ++i) {
      if (std::abs(g.cell_x(i) - jet.x) <= half) faces.push_back(g.z_face(i, j, 0));
    }
  }
  return faces;
}

/// Whether the jet blows at `since_gas_on` [s].
inline bool jet_open(const params::InletJetParams& jet, double since_gas_on) {
  return jet.enabled && since_gas_on >= jet.start && since_gas_on < jet.start + jet.duration;
}

/// The distributor's superficial velocity per face [m/s]: `inlet` everywhere, `jet_velocity`
/// on `faces`.
inline std::vector<double> inlet_profile(const GasGrid& g, double inlet,
                                         const std::vector<std::size_t>& faces,
                                         double jet_velocity) {
  std::vector<double> u(g.layer_cells(), inlet);
  for (std::size_t f : faces) u[f] = jet_velocity;
  return u;
}

}  // namespace hotbed::gas
