#pragma once
// Gas properties of one case (PHYSICS.md §1, §3): constant in space and time, evaluated once at
// the inlet temperature T_in [K] and the outlet pressure p_out [Pa].
//
//   density       ρ = GasParams::density if > 0, else the ideal gas ρ = p_out M / (R T_in)
//                 [kg/m³] (0.9213 kg/m³ for air, M = 0.028965 kg/mol, at 383.15 K, 101325 Pa)
//   table         μ, k, cp = GasParams::viscosity, conductivity, heat_capacity (the study's values)
//   physical air  Sutherland's laws with White's constants (Viscous Fluid Flow, 3rd ed., ch. 1):
//                   μ = 1.716e-5 (T/273.15)^1.5 (273.15 + 110.4)/(T + 110.4)  [Pa s]
//                   k = 0.0241   (T/273.15)^1.5 (273.15 + 194)  /(T + 194)    [W/(m K)]
//                 2.22e-5 Pa s and 0.0324 W/(m K) at 383.15 K; within 1 % of the air table of
//                 Incropera & DeWitt at 300 K and 400 K. cp = 1012 J/(kg K) (air near 380 K;
//                 1007–1014 J/(kg K) over 300–400 K).

#include "hotbed/params/case_params.h"

namespace hotbed::gas {

/// Constant gas properties (SI).
struct GasProperties {
  double density = 0.0;        ///< ρ_g [kg/m³]
  double viscosity = 0.0;      ///< μ_g [Pa s]
  double conductivity = 0.0;   ///< k_g [W/(m K)]
  double heat_capacity = 0.0;  ///< cp_g [J/(kg K)]

  /// Kinematic viscosity ν = μ/ρ [m²/s].
  double kinematic_viscosity() const { return viscosity / density; }
};

/// Sutherland viscosity of air [Pa s] at `temperature_k` [K].
double air_viscosity(double temperature_k);

/// Sutherland-type thermal conductivity of air [W/(m K)] at `temperature_k` [K].
double air_conductivity(double temperature_k);

/// The properties the case asks for; see the file comment.
GasProperties gas_properties(const params::GasParams& gas);

}  // namespace hotbed::gas
