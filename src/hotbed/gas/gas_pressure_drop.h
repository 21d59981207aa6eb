#pragma once
// The bed pressure drop reported by the gas phase (PHYSICS.md §3).
//
//   p(z = 0)  inlet pressure [Pa]: the mean over the bottom layer of cells of the pressure
//             extrapolated linearly from the two lowest cell centres to the distributor,
//             p0 + (p0 − p1)/2 (p0 alone when the grid is one cell high)
//   ΔP = p(z = 0) − p_out + ρ_g g_z H   [Pa], g_z < 0: net of the gas head ρ_g |g| H
//
// For a fluidized bed ΔP ≈ W/A, the bed weight per area.

#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_properties.h"

namespace hotbed::gas {

/// p(z = 0) [Pa]; see the file comment.
double inlet_pressure(const GasField& field);

/// ΔP [Pa] net of the gas head, for gravity `gravity_z` [m/s²] (negative: downwards) and the
/// fixed pressure at the outlet face `outlet_pressure` [Pa].
double pressure_drop(const GasField& field, const GasProperties& gas, double gravity_z,
                     double outlet_pressure);

}  // namespace hotbed::gas
