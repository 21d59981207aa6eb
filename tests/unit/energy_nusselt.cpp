// Nusselt correlations (PHYSICS.md §4) against hand values, the registry, and the check point
// of PHYSICS.md §4 with the Table 2 gas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hotbed/energy/nusselt.h"

using namespace hotbed;
using namespace hotbed::energy;

namespace {

// Table 2 gas with the ideal-gas density of air at 110 °C (PHYSICS.md §1).
constexpr double kRho = 0.9213;  // [kg/m³]
constexpr double kMu = 1.85e-5;  // [Pa s]
constexpr double kK = 0.029;     // [W/(m K)]
constexpr double kCp = 1800.0;   // [J/(kg K)]

}  // namespace

TEST(Nusselt, PrandtlAndReynolds) {
  // Pr = 1800 · 1.85e-5 / 0.029 = 1.14827586…;  Re = 0.9213 · 1e-3 · 1 · 0.75 / 1.85e-5 = 37.35
  EXPECT_NEAR(prandtl(kCp, kMu, kK), 1.1482758620689655, 1e-15);
  EXPECT_NEAR(heat_reynolds(1.0, 0.75, 1e-3, kRho, kMu), 37.35, 1e-12);
  EXPECT_NEAR(heat_reynolds(0.45, 0.75, 1e-3, kRho, kMu), 0.45 * 37.35, 1e-12);
}

TEST(Nusselt, RanzMarshallHandValues) {
  // Re = 0: conduction into still gas, Nu = 2 exactly, for any Pr.
  EXPECT_EQ(ranz_marshall_nusselt(1.0, 0.0, 0.7), 2.0);
  EXPECT_EQ(ranz_marshall_nusselt(0.4, 0.0, 1.15), 2.0);
  // Re = 100, Pr = 0.7: 2 + 0.6 · 10 · 0.88790400 = 7.32742401
  EXPECT_NEAR(ranz_marshall_nusselt(1.0, 100.0, 0.7), 7.327424010455604, 1e-13);
  // Re = 37.35, Pr = 1.14827586: 2 + 0.6 · 6.11146464 · 1.04716571 = 5.83982972
  EXPECT_NEAR(ranz_marshall_nusselt(1.0, 37.35, 1.1482758620689655), 5.839829716762926, 1e-13);
  EXPECT_EQ(ranz_marshall_nusselt(0.4, 37.35, 1.15), ranz_marshall_nusselt(1.0, 37.35, 1.15))
      << "a single-sphere correlation: no ε";
}

TEST(Nusselt, GunnHandValues) {
  // ε = 0.4, Re = 100, Pr = 0.7:
  //   (7 − 4 + 0.8) = 3.8,  (1.33 − 0.96 + 0.192) = 0.562
  //   Re^0.2 = 2.51188643, Re^0.7 = 25.11886432, Pr^⅓ = 0.88790400
  //   Nu = 3.8 (1 + 0.7 · 2.51188643 · 0.88790400) + 0.562 · 25.11886432 · 0.88790400
  //      = 3.8 · 2.56123953 + 12.53442393 = 22.26700004
  EXPECT_NEAR(gunn_nusselt(0.4, 100.0, 0.7), 22.267000039731258, 1e-12);
  // ε = 1: (7 − 10 + 5) = 2, (1.33 − 2.4 + 1.2) = 0.13; Re = 0 gives Nu = 2.
  EXPECT_EQ(gunn_nusselt(1.0, 0.0, 0.7), 2.0);
  // ε = 1, Re = 37.35, Pr = 1.14827586: 2 (1 + 0.7 · 2.06141 · 1.04717) + 0.13 · 12.6264 · 1.04717
  EXPECT_NEAR(gunn_nusselt(1.0, 37.35, 1.1482758620689655), 6.740315184492215, 1e-12);
  // Denser bed, more transfer per sphere at the same Re.
  EXPECT_GT(gunn_nusselt(0.45, 37.35, 1.15), gunn_nusselt(0.9, 37.35, 1.15));
}

TEST(Nusselt, RegistryHasEveryModel) {
  EXPECT_EQ(nusselt_model_entry(params::NusseltModel::kRanzMarshall).name, "ranz_marshall");
  EXPECT_EQ(nusselt_model_entry(params::NusseltModel::kGunn).name, "gunn");
  EXPECT_EQ(nusselt_model_entry(params::NusseltModel::kRanzMarshall).nusselt(0.5, 37.35, 1.15),
            ranz_marshall_nusselt(0.5, 37.35, 1.15));
  EXPECT_EQ(nusselt_model_entry(params::NusseltModel::kGunn).nusselt(0.5, 37.35, 1.15),
            gunn_nusselt(0.5, 37.35, 1.15));
  for (const NusseltModelEntry& e : kNusseltModels)
    EXPECT_EQ(nusselt_model_entry(e.model).name, e.name);
  EXPECT_EQ(params::EnergyParams{}.nusselt, params::NusseltModel::kRanzMarshall) << "default";
}

// PHYSICS.md §4: "at 110 °C, |U−V| = 0.75 m/s, d = 1 mm: Nu ≈ 5, h ≈ 160 W/(m² K)". With the
// Table 2 gas (μ 1.85e-5, k 0.029, cp 1800, ρ 0.9213) and ε = 1, Ranz–Marshall gives
// Re = 37.35, Pr = 1.1483, Nu = 5.8398, h = 169.36 W/(m² K), h A = 5.3204e-4 W/K. The "≈ 5,
// ≈ 160" of PHYSICS.md are what physical air at 110 °C gives (μ 2.215e-5, k 0.0325, cp 1012:
// Nu = 4.96, h = 161); the table gas is what the paper preset runs, so the assertion is on
// its value (tolerance 1e-9 relative: a closed form, only round-off), and the check that it is
// within 20 % of PHYSICS.md's rounded figures.
TEST(Nusselt, PhysicsCheckPointWithTheTableGas) {
  const double d = 1e-3, slip = 0.75;
  const double re = heat_reynolds(1.0, slip, d, kRho, kMu);
  const double nu = ranz_marshall_nusselt(1.0, re, prandtl(kCp, kMu, kK));
  const double h = heat_transfer_coefficient(nu, kK, d);
  EXPECT_NEAR(nu, 5.839829716762926, 1e-9 * 5.84);
  EXPECT_NEAR(h, 169.35506178612485, 1e-9 * 169.4);
  EXPECT_NEAR(sphere_conductance(nu, kK, d), h * kPi * d * d, 1e-18);
  EXPECT_NEAR(sphere_conductance(nu, kK, d), 5.320446179555353e-4, 1e-12);
  EXPECT_NEAR(nu, 5.0, 0.2 * 5.0);
  EXPECT_NEAR(h, 160.0, 0.2 * 160.0);
  // Physical air at 110 °C reproduces PHYSICS.md's rounded numbers.
  const double re_air = heat_reynolds(1.0, slip, d, kRho, 2.215e-5);
  const double nu_air = ranz_marshall_nusselt(1.0, re_air, prandtl(1012.0, 2.215e-5, 0.0325));
  EXPECT_NEAR(nu_air, 4.960868909682665, 1e-9 * 4.96);
  EXPECT_NEAR(heat_transfer_coefficient(nu_air, 0.0325, d), 161.2282395646866, 1e-9 * 161.2);
  std::printf("Table 2 gas: Re = %.4f, Nu = %.4f, h = %.2f W/(m^2 K); physical air: Nu = %.4f\n",
              re, nu, h, nu_air);
}
