#pragma once
// Gas–particle heat transfer coefficient from a Nusselt correlation (PHYSICS.md §4), and the
// registry params::NusseltModel → kernel.
//
//   Re = ρ d ε |U−V| / μ            particle Reynolds number, as in the drag law  [-]
//   Pr = cp μ / k                   gas Prandtl number                            [-]
//   Ranz–Marshall (default):
//     Nu = 2 + 0.6 Re^½ Pr^⅓
//   Gunn (1978):
//     Nu = (7 − 10ε + 5ε²)(1 + 0.7 Re^0.2 Pr^⅓) + (1.33 − 2.4ε + 1.2ε²) Re^0.7 Pr^⅓
//   h  = Nu k / d                   heat transfer coefficient                     [W/(m² K)]
//   h A = Nu k π d                  conductance of one sphere, A = π d² = 4π r²   [W/K]
//
// Symbols: ε voidage [-], U interstitial gas velocity [m/s], V sphere velocity [m/s], d sphere
// diameter [m], ρ gas density [kg/m³], μ gas viscosity [Pa s], k gas conductivity [W/(m K)],
// cp gas heat capacity [J/(kg K)].
//
// Both give Nu = 2 (conduction into a quiescent infinite gas) at Re = 0 (Gunn at ε = 1). The
// caller clamps ε to [voidage_floor, 1] as the drag does (coupling/drag_model.h).
// Validity: Ranz–Marshall for a single sphere, Re ≲ 200 (fitted to evaporating drops, used
// throughout CFD-DEM of beds); Gunn for fixed and fluidised beds, 0.35 ≤ ε ≤ 1, Re ≲ 1e5.
// References: W.E. Ranz & W.R. Marshall, Chem. Eng. Prog. 48 (1952) 141 and 173;
// D.J. Gunn, Int. J. Heat Mass Transfer 21 (1978) 467.
//
// A new correlation: its kernel here, one row in kNusseltModels, one case in
// nusselt_model_entry, one test.

#include <array>
#include <cmath>
#include <string_view>

#include "hotbed/coupling/drag_gidaspow.h"
#include "hotbed/params/case_params.h"

namespace hotbed::energy {

/// Gas Prandtl number Pr = cp μ / k [-] (cp [J/(kg K)], μ [Pa s], k [W/(m K)]).
inline double prandtl(double cp, double mu, double k) { return cp * mu / k; }

/// Particle Reynolds number Re = ρ d ε |slip| / μ [-], the drag law's (drag_gidaspow.h).
inline double heat_reynolds(double eps, double slip, double d, double rho, double mu) {
  return coupling::particle_reynolds(eps, slip, d, rho, mu);
}

/// Ranz–Marshall Nu = 2 + 0.6 Re^½ Pr^⅓ [-]; ε is not used (single-sphere correlation).
inline double ranz_marshall_nusselt(double /*eps*/, double re, double pr) {
  return 2.0 + 0.6 * std::sqrt(re) * std::cbrt(pr);
}

/// Gunn (1978) Nu = (7 − 10ε + 5ε²)(1 + 0.7 Re^0.2 Pr^⅓) + (1.33 − 2.4ε + 1.2ε²) Re^0.7 Pr^⅓ [-].
inline double gunn_nusselt(double eps, double re, double pr) {
  const double pr3 = std::cbrt(pr);
  return (7.0 - 10.0 * eps + 5.0 * eps * eps) * (1.0 + 0.7 * std::pow(re, 0.2) * pr3) +
         (1.33 - 2.4 * eps + 1.2 * eps * eps) * std::pow(re, 0.7) * pr3;
}

/// Heat transfer coefficient h = Nu k / d [W/(m² K)].
inline double heat_transfer_coefficient(double nu, double k, double d) { return nu * k / d; }

/// Conductance of a sphere of diameter d [m]: h A = Nu k π d [W/K] (A = π d²).
inline double sphere_conductance(double nu, double k, double d) { return nu * k * kPi * d; }

/// A Nusselt kernel on (ε [-], Re [-], Pr [-]) → Nu [-].
using NusseltKernel = double (*)(double eps, double re, double pr);

/// One registered Nusselt correlation.
struct NusseltModelEntry {
  params::NusseltModel model;
  std::string_view name;  ///< as in case files, e.g. "ranz_marshall"
  NusseltKernel nusselt;
};

inline constexpr std::array<NusseltModelEntry, 2> kNusseltModels{{
    {params::NusseltModel::kRanzMarshall, "ranz_marshall", &ranz_marshall_nusselt},
    {params::NusseltModel::kGunn, "gunn", &gunn_nusselt},
}};

/// The registry row of `model` (every NusseltModel has one).
inline const NusseltModelEntry& nusselt_model_entry(params::NusseltModel model) {
  switch (model) {
    case params::NusseltModel::kRanzMarshall:
      return kNusseltModels[0];
    case params::NusseltModel::kGunn:
      return kNusseltModels[1];
  }
  return kNusseltModels[0];  // unreachable for valid enum values
}

/// Gas properties and the correlation, fixed for a run (SI).
struct HeatTransferParams {
  params::NusseltModel model = params::NusseltModel::kRanzMarshall;
  double gas_density = 0.0;        ///< ρ_g [kg/m³]
  double gas_viscosity = 0.0;      ///< μ_g [Pa s]
  double gas_conductivity = 0.0;   ///< k_g [W/(m K)]
  double gas_heat_capacity = 0.0;  ///< cp_g [J/(kg K)]
  double voidage_floor = 0.3;      ///< lower clamp of ε [-], as the drag's
};

}  // namespace hotbed::energy
