#pragma once
// The record of a sphere that left the bed through its open top (sim/elutriation.h): who it
// was, when it left and what it carried out with it.

#include <cstdint>
#include <span>
#include <vector>

namespace hotbed::particles {

struct ElutriatedSphere {
  std::int32_t id = 0;       ///< ParticleStore::id, the sphere's index in the case's order
  double time = 0.0;         ///< simulated time it left [s]
  double mass = 0.0;         ///< [kg]
  double temperature = 0.0;  ///< its temperature as it left [K]
  std::int32_t material = 0;
};

/// The records as columns, one entry per sphere, for the files that store them.
struct ElutriatedColumns {
  std::vector<std::int32_t> id, material;
  std::vector<double> time, mass, temperature;
};

inline ElutriatedColumns elutriated_columns(std::span<const ElutriatedSphere> spheres) {
  ElutriatedColumns c;
  for (const ElutriatedSphere& e : spheres) {
    c.id.push_back(e.id);
    c.material.push_back(e.material);
    c.time.push_back(e.time);
    c.mass.push_back(e.mass);
    c.temperature.push_back(e.temperature);
  }
  return c;
}

}  // namespace hotbed::particles
