// PHYSICS.md §9 items 10–11's companion, §4: the energy balance of a heated bed closes. A small
// bed (300 PE spheres at 95 °C) fluidized by gas at 130 °C through sim::run; results.h5 holds
// the accounting (docs/model.md): enthalpy in through the distributor, out through the outlet,
// the heat the spheres took, and the changes of the gas and particle enthalpies since gas-on.
//
// Checked: in − out = ΔH_gas + ΔH_particles − heat pending (taken by the spheres in the current
// CFD step, given up by the gas in the next) to 1e-9 of what came in (the schemes conserve
// energy to round-off: a leak, a lost factor ε or a wrong sign fails by far more); the heat to
// the spheres equals their enthalpy change to 1e-9; the spheres warmed and the gas left cooler
// than it came in; and the hard bound of PHYSICS.md §4: the spheres cannot gain more than the
// gas brings, ṁ cp (T_in − T_bed) t. The same on a grid two cells thick (docs/validation.md
// §17), whose y fluxes must conserve energy as the x and z ones do.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "hotbed/io/hdf5_file.h"
#include "hotbed/sim/run.h"
#include "run_in_fresh_dir.h"

using namespace hotbed;
namespace fs = std::filesystem;

namespace {

params::CaseParams heated_bed() {
  params::CaseParams p;
  p.bridges.enabled = false;
  p.geometry.width = 0.02;
  p.geometry.height = 0.06;
  p.gas.cells_x = 6;
  p.gas.cells_z = 18;
  p.gas.inlet_superficial_velocity = 0.6;
  p.gas.inlet_temperature = 403.15;
  p.insertion.species = {{150, 1.0e-3, 0, 368.15}, {150, 0.8e-3, 0, 368.15}};
  p.numerics.dem_time_step = 2e-6;
  p.settling.duration = 0.05;
  p.numerics.duration = 0.1;
  p.output.stats_interval = 0.01;
  p.output.snapshot_interval = 0.0;
  p.output.checkpoint_interval = 0.0;
  return p;
}

void expect_balance_closes(const params::CaseParams& p, const fs::path& dir) {
  auto run = test_support::run_in_fresh_dir(p, dir);
  ASSERT_TRUE(run.ok()) << run.error().to_string();

  auto f = io::Hdf5File::open(dir / "results.h5");
  ASSERT_TRUE(f.ok());
  const auto attr = [&](const char* name) { return *f->read_attribute<double>("/", name); };
  const double in = attr("enthalpy_in_j"), out = attr("enthalpy_out_j");
  const double gas = attr("gas_enthalpy_change_j"), solids = attr("particle_enthalpy_change_j");
  const double pending = attr("heat_pending_j"), to_solids = attr("heat_to_particles_j");
  std::printf(
      "in %.6g J, out %.6g J, gas %+.4g J, particles %+.6g J, pending %.3g J; "
      "closure %.2e of in\n",
      in, out, gas, solids, pending, std::abs(in - out - (gas + solids - pending)) / in);
  EXPECT_NEAR(in - out, gas + solids - pending, 1e-9 * in);
  EXPECT_NEAR(to_solids, solids, 1e-9 * in);
  EXPECT_GT(solids, 0.0) << "the hot gas warms the spheres";

  const auto t_mean = *f->read<double>("/timeseries/mean_particle_temperature");
  const auto t_out = *f->read<double>("/timeseries/gas_outlet_temperature");
  EXPECT_GT(t_mean.back(), 368.15);
  EXPECT_LT(t_out.back(), 403.15) << "the gas gave heat to the bed";
  // ṁ cp (T_in − T_bed) t: ρ U A cp (T_in − 368.15) over the 0.1 s with gas.
  const double rho = 101325.0 * 0.028965 / (8.314462618 * 403.15);
  const double area = p.geometry.width * p.geometry.thickness;
  const double bound = rho * 0.6 * area * 1.8e3 * (403.15 - 368.15) * 0.1;
  EXPECT_LT(solids, bound);
  fs::remove_all(dir);
}

}  // namespace

TEST(HeatedBed, EnergyBalanceCloses) {
  expect_balance_closes(heated_bed(), fs::temp_directory_path() / "hotbed_heated_bed");
}

TEST(HeatedBed, EnergyBalanceClosesOnAGridTwoCellsThick) {
  params::CaseParams p = heated_bed();
  p.geometry.thickness = 0.006;
  p.gas.cells_y = 2;
  p.gas.front_back_walls = params::SideWallCondition::kNoSlip;
  expect_balance_closes(p, fs::temp_directory_path() / "hotbed_heated_bed_3d");
}
