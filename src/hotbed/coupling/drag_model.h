#pragma once
// Drag-law registry: params::DragModel → kernels of drag_gidaspow.h (PHYSICS.md §3), and the
// voidage clamp the drag applies.
//
//   ε_drag = min(1, max(ε, voidage_floor))      [-]
//   β      = kernel(ε_drag, |U−V|, d, ρ_g, μ_g)            [kg/(m³ s)]
//   γ      = β/(1−ε) evaluated with (1−ε) cancelled          [kg/(m³ s)], f = γ V_p (U−V)
//
// The deposited ε may be < floor (overpacked cell) or, by round-off, slightly > 1; the drag
// sees the clamped value (the same floor the gas solver uses, 0.3 by default), so β stays
// bounded and f stays finite for a lone particle at ε = 1. A NaN ε is taken as the floor.
// A new law: its kernels in their own header, one row in kDragModels, one case in
// drag_model_entry, one test.

#include <array>
#include <cmath>
#include <string_view>

#include "hotbed/coupling/drag_gidaspow.h"
#include "hotbed/params/case_params.h"

namespace hotbed::coupling {

/// A drag kernel on (ε [-], |slip| [m/s], d [m], ρ_g [kg/m³], μ_g [Pa s]) → [kg/(m³ s)].
using DragKernel = double (*)(double eps, double slip, double d, double rho, double mu);

/// One registered drag law.
struct DragModelEntry {
  params::DragModel model;
  std::string_view name;               ///< as in case files, e.g. "huilin_gidaspow"
  DragKernel beta;                     ///< β
  DragKernel beta_per_solid_fraction;  ///< β/(1−ε), finite at ε = 1
};

inline constexpr std::array<DragModelEntry, 2> kDragModels{{
    {params::DragModel::kGidaspow, "gidaspow", &gidaspow_beta, &gidaspow_beta_per_solid_fraction},
    {params::DragModel::kHuilinGidaspow, "huilin_gidaspow", &huilin_gidaspow_beta,
     &huilin_gidaspow_beta_per_solid_fraction},
}};

/// The registry row of `model` (every DragModel has one).
inline const DragModelEntry& drag_model_entry(params::DragModel model) {
  switch (model) {
    case params::DragModel::kGidaspow:
      return kDragModels[0];
    case params::DragModel::kHuilinGidaspow:
      return kDragModels[1];
  }
  return kDragModels[0];  // unreachable for valid enum values
}

/// ε as the drag sees it: clamped to [floor, 1]; NaN → floor.
inline double drag_voidage(double eps, double voidage_floor) {
  return std::fmin(1.0, std::fmax(eps, voidage_floor));
}

/// Gas properties and the drag law, fixed for a run.
struct DragParams {
  params::DragModel model = params::DragModel::kGidaspow;
  double gas_density = 0.0;    ///< ρ_g [kg/m³]
  double gas_viscosity = 0.0;  ///< μ_g [Pa s]
  double voidage_floor = 0.3;  ///< lower clamp of ε in the drag [-]
};

}  // namespace hotbed::coupling
