// Whether a case fits the state it starts from (casefile::check_start_state): particle count,
// geometry, the gas grid when the gas is taken, and the material densities; each mismatch names
// the field and both values. Other fields may differ.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hotbed/case/start_state_check.h"

using namespace hotbed;

namespace {

params::CaseParams settled_bed() {
  params::CaseParams p;
  p.geometry.width = 0.01;
  p.insertion.species = {{100, 1.0e-3, 0, 368.15}, {100, 0.8e-3, 0, 368.15}};
  return p;
}

std::vector<std::string> fields(const std::vector<FieldError>& problems) {
  std::vector<std::string> out;
  for (const FieldError& e : problems) out.push_back(e.field);
  return out;
}

}  // namespace

TEST(StartStateCheck, NamesEveryMismatchWithBothValues) {
  params::CaseParams next = settled_bed();
  next.insertion.species[0].count = 90;
  next.geometry.width = 0.012;
  next.geometry.walls.x_high = false;
  next.materials[0].density = 950.0;
  next.start_state.gas = true;
  next.gas.cells_z = 10;
  const auto problems = casefile::check_start_state(next, settled_bed(), "the settled bed");
  EXPECT_EQ(fields(problems),
            (std::vector<std::string>{"particles", "geometry.width_m", "geometry.walls.x_high",
                                      "gas.cells_z", "materials[0].density_kg_per_m3"}));
  EXPECT_NE(problems[0].message.find("describes 190 spheres"), std::string::npos);
  EXPECT_NE(problems[0].message.find("holds 200"), std::string::npos);
  EXPECT_NE(problems[1].message.find("0.012 m"), std::string::npos);
  EXPECT_NE(problems[1].message.find("the settled bed"), std::string::npos);
  EXPECT_NE(problems[1].message.find("0.01 m"), std::string::npos);
}

TEST(StartStateCheck, AcceptsAnotherGasBridgesAndDuration) {
  params::CaseParams next = settled_bed();
  next.gas.inlet_temperature = 403.15;
  next.gas.inlet_superficial_velocity = 1.8;
  next.bridges.enabled = false;
  next.settling.enabled = false;
  next.numerics.duration = 30.0;
  next.materials[0].viscosity_prefactor = 1e-16;
  next.agglomerates.frozen_rotation = true;
  EXPECT_TRUE(casefile::check_start_state(next, settled_bed(), "x").empty());
}

TEST(StartStateCheck, TakingTheGasNeedsAStateWithGas) {
  params::CaseParams source = settled_bed();
  source.gas.enabled = false;
  params::CaseParams next = settled_bed();
  next.start_state.gas = true;
  EXPECT_EQ(fields(casefile::check_start_state(next, source, "x")),
            std::vector<std::string>{"start_state.gas"});
}

TEST(StartStateCheck, ReadsTheSourceFromItsCaseJson) {
  params::CaseParams next = settled_bed();
  next.geometry.height = 0.3;
  const auto problems = casefile::check_start_state(
      next, R"({"geometry": {"width_m": 0.01}, "particles": {"species": [{"count": 200}]}})",
      "job j-0123456789abcdef");
  EXPECT_EQ(fields(problems), std::vector<std::string>{"geometry.height_m"});
  const auto unreadable = casefile::check_start_state(next, "{nope", "job j-0123456789abcdef");
  EXPECT_EQ(fields(unreadable), std::vector<std::string>{"start_state"});
}
