#pragma once
// Small hand-made states for physics tests: a few spheres with walls, gravity and every
// other part chosen per test, stepped by the real DemStepper.

#include <functional>

#include "hotbed/params/case_params.h"
#include "hotbed/sim/dem_stepper.h"
#include "hotbed/sim/simulation_state.h"

namespace hotbed::test_support {

/// Case parameters with only the DEM parts on: no gas, energy, bridges, settling.
inline params::CaseParams dem_only_case() {
  params::CaseParams p;
  p.gas.enabled = false;
  p.energy.enabled = false;
  p.bridges.enabled = false;
  p.settling.enabled = false;
  return p;
}

inline params::CaseParams without_walls_or_gravity(params::CaseParams p) {
  p.geometry.walls = {false, false, false, false, false};
  p.gravity.enabled = false;
  return p;
}

/// A state sized for the bed of `p`.
inline sim::SimulationState make_state(const params::CaseParams& p) {
  return sim::SimulationState(Vec3::Zero(),
                              Vec3(p.geometry.width, p.geometry.thickness, p.geometry.height),
                              p.numerics.neighbor_skin);
}

}  // namespace hotbed::test_support
