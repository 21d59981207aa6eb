#pragma once
// The voidage a bed one sphere thick would have in three dimensions (Hoomans, Kuipers, Briels
// & van Swaaij 1996, Chem. Eng. Sci. 51, 99), an alternative to the slab voidage of
// voidage_deposition.h (gas.voidage_model = VOIDAGE_MODEL_MONOLAYER_3D; default off):
//
//   ε_2D = 1 − Σ_p w_pc π r_p² / (dx dz)                   the monolayer's area voidage [-]
//   ε_3D = 1 − (2 / √(π √3)) (1 − ε_2D)^{3/2}              2/√(π√3) = 0.8574
//
// with the CIC weights w_pc of voidage_deposition.h. The conversion maps the densest monolayer
// (hexagonal, 1 − ε_2D = π/(2√3)) onto the densest bulk packing (FCC, ε = 0.2595), so a
// drag law made for bulk beds (Ergun's, Wen–Yu's) sees the packing it was fitted on rather
// than the slab's, which counts the empty space beside each sphere in the 1-mm plate gap
// (ε ≈ 0.5 for a packed monolayer). The slab voidage is what MFiX-DEM also takes for beds
// one particle thick; both are idealisations of a bed that is not.

#include <vector>

#include "hotbed/gas/gas_grid.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::coupling {

/// The Hoomans conversion 1 − 0.8574 (1 − ε_2D)^{3/2} [-]; ε_2D clamped to [0, 1].
double monolayer_to_bulk_voidage(double area_voidage);

/// ε_3D of every cell (cell order of the grid) from the spheres' projected areas; spheres
/// above the outlet deposit nothing, as for the slab voidage.
void deposit_monolayer_voidage(const gas::GasGrid& grid, const particles::ParticleStore& p,
                               std::vector<double>& voidage);

}  // namespace hotbed::coupling
