#pragma once
// The record of a sphere that left the bed through its open top (sim/elutriation.h): who it
// was, when it left and what it carried out with it.

#include <cstdint>

namespace hotbed::particles {

struct ElutriatedSphere {
  std::int32_t id = 0;       ///< ParticleStore::id, the sphere's index in the case's order
  double time = 0.0;         ///< simulated time it left [s]
  double mass = 0.0;         ///< [kg]
  double temperature = 0.0;  ///< its temperature as it left [K]
  std::int32_t material = 0;
};

}  // namespace hotbed::particles
