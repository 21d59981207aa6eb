#pragma once
// The gas energy equation (PHYSICS.md §4) on the staggered GasGrid, transported by the gas
// solver's own fluxes (gas_face_flux.h), explicit in time, conservative:
//
//   ∂(ε ρ cp T)/∂t + ∇·(ε ρ cp u T) = ∇·(ε k ∇T) − S                                [W/m³]
//
// T gas temperature at the cell centres [K], ε the gas solver's clamped voidage (max(ε, ε_floor))
// [-], u interstitial velocity [m/s], ρ, cp, k constant gas density [kg/m³], heat capacity
// [J/(kg K)] and conductivity [W/(m K)], S the heat the particles take per volume [W/m³]
// (HeatCoupling::heat_uptake; S > 0 cools the gas).
//
// One step of Δt, per cell c of volume V, finite volumes with first-order upwind T:
//
//   ρ cp V (ε_c^{n+1} T_c^{n+1} − ε_c^n T_c^n)/Δt
//       = − Σ_f ρ cp F_f T_up,f  +  Σ_f ε_f k A_f (T_nb − T_c)/h_f  −  S_c V
//
//   F_f = ε_f u_f A_f the gas solver's volume flux out of c [m³/s] (gas_face_flux.h), T_up the
//   temperature of the cell it comes from; h_f = dx, dy or dz, ε_f the same face voidage. All
//   terms on the right use Tⁿ. Because the fluxes satisfy the gas step's discrete continuity
//   Σ_f F_f + (ε^{n+1} − ε^n) V/Δt = 0, a uniform T (with T_in equal to it and S = 0) stays
//   uniform, and because each face flux leaves one cell and enters the other, the total
//   enthalpy changes by exactly what crosses the boundary and goes to the particles.
//
// Boundaries:
//   inlet (z-face k = 0)     advective flux ρ cp U A_z T_in in, U the inlet superficial
//                            velocity (the gas solver's ε_f w = ε_f U/ε_f at that face); no
//                            conduction across the distributor
//   outlet (z-face k = nz)   upwind: outflow carries the top cell's T; an inflowing face also
//                            brings the top cell's T (zero gradient); no conduction
//   side walls (x = 0, W)    adiabatic, impermeable (u = 0): no flux
//   front and back (y = 0, t) adiabatic, impermeable (v = 0): no flux
//
// Energy ledger: step() adds inflow Σ ρ cp U A_z T_in Δt, outflow Σ ρ cp F T_top Δt (signed;
// a backflow counts negative) and to_particles Σ_c S_c V Δt, so that with
// gas_enthalpy() = Σ_c ρ cp ε_c T_c V (the scheme's storage, ε from field.voidage)
//
//   H^{n+1} − H^n = inflow − outflow − to_particles           to round-off, every step.
//
// Use: call step() AFTER GasSolver::step() on the same field, with the same voidage (ε^{n+1})
// and voidage_old (ε^n) and the new u, v, w (the fluxes that satisfy that step's continuity).
// H^n is gas_enthalpy() of the field after the previous step (when voidage_old of this step
// is voidage of the previous, as the engine sets it).
//
// Stability (explicit): upwind needs the CFL number of the gas (gas_step_limits.h, ≤ 1);
// conduction needs α Δt (1/dx² + 1/dz², + 1/dy² more than one cell thick) ≤ ½, α = k/(ρ cp)
// (energy_step_limits.h). For a strongly non-uniform ε the diffusion bound is sharper by up to max
// ε_f/ε_c. Validity: constant gas properties (PHYSICS.md §1), no viscous heating or pressure work
// (low Mach), no radiation, walls adiabatic (PHYSICS.md §4). First order in space and time.

#include <vector>

#include "hotbed/core/error.h"
#include "hotbed/energy/gas_face_flux.h"
#include "hotbed/gas/gas_field.h"
#include "hotbed/gas/gas_grid.h"
#include "hotbed/params/case_params.h"

namespace hotbed::energy {

/// Energy that crossed the gas domain's boundaries, summed over steps [J].
struct EnergyLedger {
  double inflow_j = 0;        ///< Σ ρ cp U A T_in Δt through the distributor [J]
  double outflow_j = 0;       ///< Σ ρ cp F T_up Δt through the outlet [J] (backflow negative)
  double to_particles_j = 0;  ///< Σ S V Δt, the heat the particles took [J]
};

/// Advances the gas temperature by explicit conservative steps; see the file comment. Holds
/// the constants and scratch storage only, so one solver serves any field on its grid.
class GasEnergySolver {
 public:
  /// The case's grid, gas_properties(gas) (ρ, cp, k), gas.inlet_superficial_velocity,
  /// gas.inlet_temperature and gas.voidage_floor.
  explicit GasEnergySolver(const params::CaseParams& params);
  /// On `grid`, for gas density ρ [kg/m³], heat capacity cp [J/(kg K)], conductivity
  /// k [W/(m K)], inlet superficial velocity U [m/s], inlet temperature T_in [K] and the gas
  /// solver's voidage floor ε_floor [-].
  GasEnergySolver(const gas::GasGrid& grid, double gas_density, double gas_heat_capacity,
                  double gas_conductivity, double inlet_superficial_velocity,
                  double inlet_temperature, double voidage_floor);

  /// Advances field.temperature by `dt` [s] with the particles' uptake S [W/m³] per cell
  /// (`uptake_w_per_m3`, empty: no particles) and adds the step to the ledger. Call after the
  /// gas step of the same dt (see the file comment). Errors (a field or uptake that does not
  /// match the grid, dt not positive, an inlet flux ε_f w A_z of the field that is not U A_z
  /// within 1e-9 relative, a non-finite result) leave the field and the ledger unchanged.
  Status step(gas::GasField& field, const std::vector<double>& uptake_w_per_m3, double dt);

  /// H = Σ_c ρ cp ε_c T_c V_c [J], ε_c = max(field.voidage, ε_floor): the scheme's storage.
  double gas_enthalpy(const gas::GasField& field) const;

  /// The ledger summed over every step since construction (or set_ledger).
  const EnergyLedger& ledger() const { return ledger_; }
  /// The ledger of the last successful step alone.
  const EnergyLedger& last_step() const { return last_step_; }
  /// Replaces the summed ledger (zero it, or restore it from a checkpoint).
  void set_ledger(const EnergyLedger& ledger) { ledger_ = ledger; }

  const gas::GasGrid& grid() const { return grid_; }
  double inlet_temperature() const { return inlet_temperature_; }
  double inlet_superficial_velocity() const { return inlet_velocity_; }
  /// U [m/s] from the next step on; the gas solver's of the same step (a ramped inlet).
  void set_inlet_velocity(double u) { inlet_velocity_ = u; }
  /// The distributor's superficial velocity face by face (gas/inlet_jet.h), as the gas solver
  /// was given it; empty: uniform.
  void set_inlet_profile(std::vector<double> u) { inlet_profile_ = std::move(u); }
  double voidage_floor() const { return voidage_floor_; }
  /// α = k/(ρ cp) [m²/s].
  double thermal_diffusivity() const { return conductivity_ / rho_cp_; }

 private:
  gas::GasGrid grid_;
  double rho_cp_;  // ρ cp [J/(m³ K)]
  double conductivity_;
  double inlet_velocity_;
  std::vector<double> inlet_profile_;  // per distributor face [m/s]; empty: uniform
  double inlet_temperature_;
  double voidage_floor_;
  EnergyLedger ledger_, last_step_;
  FaceFluxes flux_;             // scratch: ε_f and F_f of the step
  std::vector<double> rate_;    // scratch: net advective + conductive inflow per cell [W]
  std::vector<double> t_next_;  // scratch: T^{n+1}
};

}  // namespace hotbed::energy
