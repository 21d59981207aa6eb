#pragma once
// Vertical temperature profiles (PHYSICS.md §7, the paper's Fig. 2) and the gas outlet
// temperature of a stats frame:
//
//   gas_temperature_profile[k]       mean T_g of the cells of layer k                   [K]
//   particle_temperature_profile[k]  mean T of the spheres whose centre lies in layer k   [K]
//                                    (NaN for a layer without spheres)
//   gas_outlet_temperature           Σ w T / Σ w over the top cells, weighted by the
//                                    outflow w at the outlet faces (the mixing-cup
//                                    temperature); the plain mean when nothing flows out [K]

#include <vector>

#include "hotbed/gas/gas_field.h"
#include "hotbed/particles/particle_store.h"

namespace hotbed::stats {

std::vector<double> gas_temperature_profile(const gas::GasField& gas);

std::vector<double> particle_temperature_profile(const gas::GasGrid& grid,
                                                 const particles::ParticleStore& p);

double gas_outlet_temperature(const gas::GasField& gas);

}  // namespace hotbed::stats
