// Gas properties of a case (PHYSICS.md §1, §3): table values, ideal-gas density, Sutherland air.
#include "hotbed/gas/gas_properties.h"

#include <gtest/gtest.h>

using namespace hotbed;
using namespace hotbed::gas;

TEST(GasProperties, TableValuesAndIdealGasDensityByDefault) {
  const params::GasParams p;
  const GasProperties g = gas_properties(p);
  EXPECT_NEAR(g.density, 0.9213, 0.00005);  // 101325 Pa, 383.15 K, M = 0.028965 kg/mol
  EXPECT_DOUBLE_EQ(g.viscosity, p.viscosity);
  EXPECT_DOUBLE_EQ(g.conductivity, p.conductivity);
  EXPECT_DOUBLE_EQ(g.heat_capacity, p.heat_capacity);
  EXPECT_DOUBLE_EQ(g.kinematic_viscosity(), g.viscosity / g.density);
}

TEST(GasProperties, GivenDensityWins) {
  params::GasParams p;
  p.density = 1.2;
  EXPECT_DOUBLE_EQ(gas_properties(p).density, 1.2);
}

TEST(GasProperties, IdealGasDensityFollowsTheInletTemperature) {
  params::GasParams p;
  p.inlet_temperature = 2.0 * 383.15;
  EXPECT_NEAR(gas_properties(p).density, 0.9213 / 2.0, 0.00005);
}

TEST(GasProperties, PhysicalAirAtTheInletTemperature) {
  params::GasParams p;
  p.properties = params::GasProperties::kPhysicalAir;
  const GasProperties g = gas_properties(p);
  EXPECT_NEAR(g.viscosity, 2.2155e-5, 0.0005e-5);  // Sutherland at 383.15 K
  EXPECT_NEAR(g.conductivity, 0.0324, 0.0001);
  EXPECT_DOUBLE_EQ(g.heat_capacity, 1012.0);
  EXPECT_NEAR(g.density, 0.9213, 0.00005);
  // Sutherland's reference points and the air table (Incropera & DeWitt) at 300 K, 400 K.
  EXPECT_DOUBLE_EQ(air_viscosity(273.15), 1.716e-5);
  EXPECT_DOUBLE_EQ(air_conductivity(273.15), 0.0241);
  EXPECT_NEAR(air_viscosity(300.0), 1.846e-5, 0.01 * 1.846e-5);
  EXPECT_NEAR(air_viscosity(400.0), 2.301e-5, 0.01 * 2.301e-5);
  EXPECT_NEAR(air_conductivity(300.0), 0.0263, 0.01 * 0.0263);
  EXPECT_NEAR(air_conductivity(400.0), 0.0338, 0.01 * 0.0338);
}
