#pragma once
// Lumped heating of one sphere by the surrounding gas (PHYSICS.md §4):
//
//   m c_p dT/dt = h A (T_g − T)                                                    [W]
//
// With h A [W/K] and T_g [K] frozen over a step of dt [s] (they are, for one CFD step: the
// coupling freezes them, heat_coupling.h), the equation is linear with the exact solution
//
//   T(dt) = T_g + (T − T_g) exp(−h A dt / (m c_p))
//   ΔT    = (T_g − T) (1 − exp(−x)),  x = h A dt / (m c_p)     (evaluated as −expm1(−x))
//   Q     = m c_p ΔT                   heat the sphere took from the gas           [J]
//
// which this kernel applies: unconditionally stable (T stays between T and T_g for any dt),
// exact for constant T_g and h, and accurate for x ~ 1e-7 per DEM sub-step (expm1, not
// 1 − exp). Q > 0 when the sphere heats up.
//
// Symbols: T sphere temperature [K], T_g gas temperature at the sphere [K], h heat transfer
// coefficient [W/(m² K)] (nusselt.h), A = 4π r² surface [m²], m mass [kg], c_p particle heat
// capacity [J/(kg K)], m c_p heat capacity of the sphere [J/K].
// Validity: Biot number h r/(3 k_p) ≪ 1 (≈ 0.07 for 1 mm PE at h ≈ 170 W/(m² K),
// k_p ≈ 0.4 W/(m K)): uniform temperature inside the sphere. No radiation, no contact
// conduction (off by default, PHYSICS.md §4).

#include <cmath>

namespace hotbed::energy {

/// The state after one lumped heating step.
struct LumpedHeating {
  double temperature = 0.0;  ///< T after the step [K]
  double heat = 0.0;         ///< Q = m c_p ΔT taken from the gas [J]
};

/// The step's decay 1 − exp(−x) = −expm1(−x), x = h A dt / (m c_p): what one step of `dt` [s]
/// multiplies T_g − T by. It depends only on values the coupling freezes for a CFD step
/// (conductance h A [W/K], heat capacity m c_p [J/K]) and dt, so the engine evaluates it once
/// per sphere and CFD step, not per DEM sub-step. Negative (no exchange) when the conductance or
/// the heat capacity is not positive.
inline double lumped_heating_decay(double conductance, double heat_capacity, double dt) {
  if (!(conductance > 0.0) || !(heat_capacity > 0.0)) return -1.0;
  const double x = conductance * dt / heat_capacity;
  return -std::expm1(-x);
}

/// One exact step from `temperature` [K] with the gas at `gas_temperature` [K], given the
/// step's decay (lumped_heating_decay) and m c_p = `heat_capacity` [J/K]; a negative decay
/// leaves the temperature unchanged (no exchange).
inline LumpedHeating lumped_heating_step_with(double temperature, double gas_temperature,
                                              double heat_capacity, double decay) {
  if (decay < 0.0) return {temperature, 0.0};
  const double dtemp = (gas_temperature - temperature) * decay;
  return {temperature + dtemp, heat_capacity * dtemp};
}

/// One exact step of `dt` [s] of m c_p dT/dt = h A (T_g − T) from `temperature` [K], with the
/// conductance h A = `conductance` [W/K] and the gas temperature `gas_temperature` [K] held
/// fixed; `heat_capacity` = m c_p [J/K]. A zero (or negative) conductance or heat capacity
/// leaves the temperature unchanged (no exchange).
inline LumpedHeating lumped_heating_step(double temperature, double gas_temperature,
                                         double conductance, double heat_capacity, double dt) {
  return lumped_heating_step_with(temperature, gas_temperature, heat_capacity,
                                  lumped_heating_decay(conductance, heat_capacity, dt));
}

/// Time constant τ = m c_p / (h A) [s] of the lumped sphere.
inline double heating_time_constant(double conductance, double heat_capacity) {
  return heat_capacity / conductance;
}

}  // namespace hotbed::energy
