#pragma once
// The evolving state of the gas on a GasGrid (everything the checkpoint must hold).
//
//   u, v, w    interstitial gas velocity on x-, y- and z-faces [m/s] (v = 0 on a grid one cell
//              thick, whose y-faces are all plates)
//   pressure   at cell centres [Pa], absolute (outlet pressure at the top face)
//   voidage    ε at cell centres [-], as deposited from the particles (not clamped)
//   voidage_old  ε of the previous gas step, for ∂ε/∂t in the continuity equation
//   temperature  gas temperature at cell centres [K] (energy equation; constant without it)

#include <algorithm>
#include <vector>

#include "hotbed/gas/gas_grid.h"

namespace hotbed::gas {

/// ε as the gas and energy solvers use it: clamped below at the floor, max(ε, floor) [-].
inline double solver_voidage(double eps, double voidage_floor) {
  return std::max(eps, voidage_floor);
}

struct GasField {
  GasGrid grid;
  std::vector<double> u;
  std::vector<double> v;
  std::vector<double> w;
  std::vector<double> pressure;
  std::vector<double> voidage;
  std::vector<double> voidage_old;
  std::vector<double> temperature;

  GasField() = default;
  /// Gas at rest at `pressure_pa`, ε = 1 and `temperature_k` everywhere.
  GasField(const GasGrid& g, double pressure_pa, double temperature_k)
      : grid(g),
        u(g.x_faces(), 0.0),
        v(g.y_faces(), 0.0),
        w(g.z_faces(), 0.0),
        pressure(g.cells(), pressure_pa),
        voidage(g.cells(), 1.0),
        voidage_old(g.cells(), 1.0),
        temperature(g.cells(), temperature_k) {}
};

/// The particles' drag on the gas, per cell, for the implicit momentum predictor:
/// F = K (u − V̄) with K = Σ_i w_ic β_i V_p,i / ((1 − ε_i) V_c)  [kg/(m³ s)] and
/// K V̄ = Σ_i w_ic β_i V_p,i V_i / ((1 − ε_i) V_c) [N/m³ per (m/s)·(m/s)] in x, y and z
/// (w_ic the particle's deposition weights). All zeros: no particles.
struct MomentumExchange {
  std::vector<double> coefficient;          ///< K per cell [kg/(m³ s)]
  std::vector<double> particle_momentum_x;  ///< K V̄_x per cell [kg/(m² s²)]
  std::vector<double> particle_momentum_y;  ///< K V̄_y per cell [kg/(m² s²)]
  std::vector<double> particle_momentum_z;  ///< K V̄_z per cell [kg/(m² s²)]

  explicit MomentumExchange(std::size_t cells = 0)
      : coefficient(cells, 0.0),
        particle_momentum_x(cells, 0.0),
        particle_momentum_y(cells, 0.0),
        particle_momentum_z(cells, 0.0) {}
};

}  // namespace hotbed::gas
