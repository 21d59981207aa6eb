#include "hotbed/gas/gas_properties.h"

#include <cmath>

#include "hotbed/core/constants.h"

namespace hotbed::gas {
namespace {

// Sutherland's law: a_ref (T/T_ref)^1.5 (T_ref + S)/(T + S).
double sutherland(double temperature_k, double a_ref, double s) {
  return a_ref * std::pow(temperature_k / kZeroCelsius, 1.5) * (kZeroCelsius + s) /
         (temperature_k + s);
}

constexpr double kAirViscosityRef = 1.716e-5;         // μ at 273.15 K [Pa s]
constexpr double kAirViscositySutherland = 110.4;     // [K]
constexpr double kAirConductivityRef = 0.0241;        // k at 273.15 K [W/(m K)]
constexpr double kAirConductivitySutherland = 194.0;  // [K]
constexpr double kAirHeatCapacity = 1012.0;           // [J/(kg K)]

}  // namespace

double air_viscosity(double temperature_k) {
  return sutherland(temperature_k, kAirViscosityRef, kAirViscositySutherland);
}

double air_conductivity(double temperature_k) {
  return sutherland(temperature_k, kAirConductivityRef, kAirConductivitySutherland);
}

GasProperties gas_properties(const params::GasParams& gas) {
  GasProperties g;
  const double t_in = gas.inlet_temperature;
  g.density = gas.density > 0.0 ? gas.density
                                : gas.outlet_pressure * gas.molar_mass / (kGasConstant * t_in);
  if (gas.properties == params::GasProperties::kPhysicalAir) {
    g.viscosity = air_viscosity(t_in);
    g.conductivity = air_conductivity(t_in);
    g.heat_capacity = kAirHeatCapacity;
  } else {
    g.viscosity = gas.viscosity;
    g.conductivity = gas.conductivity;
    g.heat_capacity = gas.heat_capacity;
  }
  return g;
}

}  // namespace hotbed::gas
