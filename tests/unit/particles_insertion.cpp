// Initial particles: random insertion without overlap inside the walls, reproducible from the
// seed; explicit lists; particle files with types mapped to materials.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hotbed/core/constants.h"
#include "hotbed/params/case_params.h"
#include "hotbed/particles/insertion.h"
#include "hotbed/particles/particle_store.h"

using hotbed::Vec3;
using hotbed::params::CaseParams;
using hotbed::params::InsertionKind;
using hotbed::params::SpeciesParams;
using hotbed::particles::ParticleStore;

namespace {

const std::string kBench = std::string(HOTBED_SOURCE_DIR) + "/tests/data";

/// The reference bed: 2500 spheres of 1.0 mm and 2500 of 0.8 mm in the 0.06 × 0.001 × 0.24 m
/// bed (PHYSICS.md §1), the larger ones listed second so that placement order and store
/// order differ.
CaseParams paper_bed(std::uint64_t seed) {
  CaseParams p;
  p.seed = seed;
  p.insertion.kind = InsertionKind::kRandom;
  p.insertion.species = {SpeciesParams{2500, 0.8e-3, 0, 370.0},
                         SpeciesParams{2500, 1.0e-3, 0, 380.0}};
  return p;
}

/// Pairs closer than the sum of their radii, by brute force.
int count_overlaps(const ParticleStore& s) {
  int overlaps = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const double reach = s.radius[i] + s.radius[j];
      if ((s.position[i] - s.position[j]).squaredNorm() < reach * reach) ++overlaps;
    }
  }
  return overlaps;
}

/// Spheres reaching outside [low, high] on any axis. The slack of 1e-15 m (a few ulps of the
/// bed's 0.24 m) allows for the rounding of centre ± radius.
int count_outside(const ParticleStore& s, const Vec3& low, const Vec3& high) {
  int outside = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      if (s.position[i][a] - s.radius[i] < low[a] - 1e-15 ||
          s.position[i][a] + s.radius[i] > high[a] + 1e-15) {
        ++outside;
        break;
      }
    }
  }
  return outside;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(RandomInsertion, PaperBedHasNoOverlapAndStaysInsideTheWalls) {
  const CaseParams p = paper_bed(12345);
  ParticleStore store;
  const auto start = std::chrono::steady_clock::now();
  const auto status = hotbed::particles::insert_particles(p, store);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(status.ok()) << status.error().to_string();
  ASSERT_EQ(store.size(), 5000u);
  EXPECT_LT(seconds, 1.0) << "inserting 5000 spheres should take milliseconds";

  EXPECT_EQ(count_overlaps(store), 0);
  const auto& g = p.geometry;
  EXPECT_EQ(count_outside(store, Vec3::Zero(), Vec3(g.width, g.thickness, g.height)), 0);

  // Store order is species order: 2500 of 0.8 mm, then 2500 of 1.0 mm.
  const double m08 = 920.0 * 4.0 / 3.0 * hotbed::kPi * std::pow(0.4e-3, 3);
  for (std::size_t i = 0; i < store.size(); ++i) {
    const bool small = i < 2500;
    ASSERT_EQ(store.radius[i], small ? 0.4e-3 : 0.5e-3) << i;
    ASSERT_EQ(store.temperature[i], small ? 370.0 : 380.0) << i;
    ASSERT_EQ(store.material[i], 0);
    ASSERT_EQ(store.body[i], -1);
    ASSERT_EQ(store.velocity[i], Vec3::Zero());
    if (!small) {
      // A sphere as thick as the bed sits exactly in its middle.
      ASSERT_EQ(store.position[i].y(), g.thickness / 2) << i;
    }
  }
  EXPECT_DOUBLE_EQ(store.mass[0], m08);
  EXPECT_NEAR(store.mass[4999], 4.817e-7, 0.0005e-7);  // PHYSICS.md §8
}

TEST(RandomInsertion, SameSeedSamePositionsOtherSeedOthers) {
  const CaseParams p = paper_bed(7);
  ParticleStore a, b, c;
  ASSERT_TRUE(hotbed::particles::insert_particles(p, a).ok());
  ASSERT_TRUE(hotbed::particles::insert_particles(p, b).ok());
  ASSERT_TRUE(hotbed::particles::insert_particles(paper_bed(8), c).ok());
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  std::size_t same_as_other_seed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.position[i], b.position[i]) << i;
    if (a.position[i] == c.position[i]) ++same_as_other_seed;
  }
  EXPECT_EQ(same_as_other_seed, 0u);
}

TEST(RandomInsertion, ExplicitRegionAndSeveralMaterials) {
  CaseParams p;
  p.materials.push_back(hotbed::params::MaterialParams{});
  p.materials[1].name = "heavy";
  p.materials[1].density = 2000.0;
  p.insertion.region_min = Vec3(0.01, 0.0, 0.05);
  p.insertion.region_max = Vec3(0.03, 0.001, 0.08);
  p.insertion.species = {SpeciesParams{100, 0.5e-3, 1, 400.0}, SpeciesParams{0, 0.9e-3, 0},
                         SpeciesParams{60, 0.7e-3, 0, 390.0}};
  ParticleStore store;
  const auto status = hotbed::particles::insert_particles(p, store);
  ASSERT_TRUE(status.ok()) << status.error().to_string();
  ASSERT_EQ(store.size(), 160u);
  EXPECT_EQ(count_overlaps(store), 0);
  EXPECT_EQ(count_outside(store, p.insertion.region_min, p.insertion.region_max), 0);
  int heavy = 0;
  for (std::size_t i = 0; i < store.size(); ++i) {
    if (store.material[i] == 1) {
      ++heavy;
      EXPECT_EQ(store.radius[i], 0.25e-3);
      EXPECT_DOUBLE_EQ(store.mass[i], 2000.0 * 4.0 / 3.0 * hotbed::kPi * std::pow(0.25e-3, 3));
    }
  }
  EXPECT_EQ(heavy, 100);
}

TEST(RandomInsertion, TooFullRegionNamesTheSpecies) {
  CaseParams p;
  p.insertion.region_min = Vec3(0.0, 0.0, 0.0);
  p.insertion.region_max = Vec3(0.005, 0.001, 0.005);
  p.insertion.max_attempts_per_particle = 500;
  p.insertion.species = {SpeciesParams{5, 1.0e-3, 0}, SpeciesParams{1000, 0.8e-3, 0}};
  ParticleStore store;
  store.add(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 1e-3, 920.0, 300.0, 0);
  const auto status = hotbed::particles::insert_particles(p, store);
  ASSERT_FALSE(status.ok());
  const std::string& message = status.error().message;
  EXPECT_TRUE(contains(message, "species[1]")) << message;
  EXPECT_TRUE(contains(message, "of 1000")) << message;
  EXPECT_TRUE(contains(message, "too full")) << message;
  EXPECT_TRUE(contains(message, "500 attempts")) << message;
  EXPECT_EQ(store.size(), 1u) << "a failed insertion leaves the store as it was";
}

TEST(RandomInsertion, BadSpeciesAreErrors) {
  CaseParams p;
  p.insertion.species = {SpeciesParams{10, 1.2e-3, 0}};
  ParticleStore store;
  auto status = hotbed::particles::insert_particles(p, store);
  ASSERT_FALSE(status.ok());
  EXPECT_TRUE(contains(status.error().message, "species[0].diameter")) << status.error().message;
  EXPECT_TRUE(contains(status.error().message, "along y")) << status.error().message;

  p.insertion.species = {SpeciesParams{10, 0.8e-3, 3}};
  status = hotbed::particles::insert_particles(p, store);
  ASSERT_FALSE(status.ok());
  EXPECT_TRUE(contains(status.error().message, "species[0].material")) << status.error().message;

  p.insertion.species = {SpeciesParams{10, 0.8e-3, 0}};
  p.insertion.region_min = Vec3(0.02, 0.0, 0.0);
  p.insertion.region_max = Vec3(0.01, 0.001, 0.1);
  status = hotbed::particles::insert_particles(p, store);
  ASSERT_FALSE(status.ok());
  EXPECT_TRUE(contains(status.error().message, "insertion.region")) << status.error().message;
}

TEST(RandomInsertion, NoSpeciesGivesAnEmptyStore) {
  CaseParams p;
  ParticleStore store;
  store.resize(4);
  ASSERT_TRUE(hotbed::particles::insert_particles(p, store).ok());
  EXPECT_EQ(store.size(), 0u);
}

TEST(ExplicitInsertion, CopiesTheList) {
  CaseParams p;
  p.insertion.kind = InsertionKind::kExplicit;
  hotbed::params::ExplicitParticle a;
  a.position = Vec3(0.01, 0.0005, 0.01);
  a.velocity = Vec3(0.0, 0.0, -1.0);
  a.angular_velocity = Vec3(0.0, 3.0, 0.0);
  a.diameter = 1e-3;
  a.temperature = 400.0;
  hotbed::params::ExplicitParticle b = a;
  b.position.z() = 0.0115;
  b.velocity.z() = 1.0;
  p.insertion.particles = {a, b};
  ParticleStore store;
  ASSERT_TRUE(hotbed::particles::insert_particles(p, store).ok());
  ASSERT_EQ(store.size(), 2u);
  EXPECT_EQ(store.position[1], b.position);
  EXPECT_EQ(store.velocity[0], a.velocity);
  EXPECT_EQ(store.angular_velocity[0], a.angular_velocity);
  EXPECT_EQ(store.radius[0], 0.5e-3);
  EXPECT_EQ(store.temperature[1], 400.0);
  EXPECT_NEAR(store.mass[0], 4.817e-7, 0.0005e-7);

  p.insertion.particles[1].material = 1;
  const auto status = hotbed::particles::insert_particles(p, store);
  ASSERT_FALSE(status.ok());
  EXPECT_TRUE(contains(status.error().message, "particles[1].material")) << status.error().message;
}

TEST(FileInsertion, BenchFillWithTypesMappedToMaterials) {
  CaseParams p;
  p.materials.push_back(hotbed::params::MaterialParams{});
  p.materials[1].density = 1500.0;  // the file's 920 wins
  p.insertion.kind = InsertionKind::kFile;
  p.insertion.file = "fill.data";
  p.insertion.file_type_material = {1, 0};
  p.insertion.file_temperature = 375.0;
  ParticleStore store;
  const auto status = hotbed::particles::insert_particles(p, store, kBench);
  ASSERT_TRUE(status.ok()) << status.error().to_string();
  ASSERT_EQ(store.size(), 5000u);
  // Atom 1: type 1, 1 mm; atom 2: type 2, 0.8 mm (fill.data lines 11 and 12).
  EXPECT_EQ(store.material[0], 1);
  EXPECT_EQ(store.material[1], 0);
  EXPECT_EQ(store.radius[0], 0.5e-3);
  EXPECT_EQ(store.radius[1], 0.4e-3);
  EXPECT_EQ(store.position[0], Vec3(3.2685455456e-02, 5.0000000000e-04, 2.1672961865e-01));
  EXPECT_EQ(store.temperature[0], 375.0);
  EXPECT_NEAR(store.mass[0], 4.817e-7, 0.0005e-7);
  int material_1 = 0;
  for (const auto m : store.material) material_1 += m == 1 ? 1 : 0;
  EXPECT_EQ(material_1, 2500);
  EXPECT_EQ(count_overlaps(store), 0);

  p.insertion.file_type_material = {0};
  const auto unmapped = hotbed::particles::insert_particles(p, store, kBench);
  ASSERT_FALSE(unmapped.ok());
  EXPECT_TRUE(contains(unmapped.error().message, "file_type_material")) << unmapped.error().message;
  EXPECT_TRUE(contains(unmapped.error().message, "atom type 2")) << unmapped.error().message;
}

TEST(FileInsertion, PackedBedKeepsVelocities) {
  CaseParams p;
  p.insertion.kind = InsertionKind::kFile;
  p.insertion.file = kBench + "/packed.data";
  ParticleStore store;
  const auto status = hotbed::particles::insert_particles(p, store, "/nonexistent");
  ASSERT_TRUE(status.ok()) << status.error().to_string();
  ASSERT_EQ(store.size(), 5000u);
  EXPECT_EQ(store.velocity[2878],
            Vec3(0.001853267897495302, -0.0008564306384525746, -1.30010549213098e-07));
  EXPECT_EQ(store.angular_velocity[2878],
            Vec3(2.1397348283497775, 4.630074944025738, -94.35105903752216));
  for (const auto m : store.material) ASSERT_EQ(m, 0);
}

TEST(FileInsertion, CsvDefaultsFromMaterialAndFileTemperature) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "hotbed_particles_insertion.csv";
  {
    std::ofstream out(path);
    out << "x,y,z,diameter,material\n0.01,0.0005,0.02,0.001,1\n0.02,0.0005,0.02,0.0008,0\n";
  }
  CaseParams p;
  p.materials.push_back(hotbed::params::MaterialParams{});
  p.materials[1].density = 1000.0;
  p.insertion.kind = InsertionKind::kFile;
  p.insertion.file = path.string();
  p.insertion.file_temperature = 360.0;
  ParticleStore store;
  auto status = hotbed::particles::insert_particles(p, store);
  ASSERT_TRUE(status.ok()) << status.error().to_string();
  ASSERT_EQ(store.size(), 2u);
  EXPECT_EQ(store.material[0], 1);
  EXPECT_DOUBLE_EQ(store.mass[0], 1000.0 * 4.0 / 3.0 * hotbed::kPi * std::pow(0.5e-3, 3));
  EXPECT_DOUBLE_EQ(store.mass[1], 920.0 * 4.0 / 3.0 * hotbed::kPi * std::pow(0.4e-3, 3));
  EXPECT_EQ(store.temperature[1], 360.0);

  p.materials.pop_back();
  status = hotbed::particles::insert_particles(p, store);
  std::filesystem::remove(path);
  ASSERT_FALSE(status.ok());
  EXPECT_TRUE(contains(status.error().message, "material 1")) << status.error().message;
}

TEST(FileInsertion, MissingFileIsAnError) {
  CaseParams p;
  p.insertion.kind = InsertionKind::kFile;
  p.insertion.file = "missing.csv";
  ParticleStore store;
  const auto status = hotbed::particles::insert_particles(p, store, "/nonexistent");
  ASSERT_FALSE(status.ok());
  EXPECT_TRUE(contains(status.error().message, "/nonexistent/missing.csv"))
      << status.error().message;
}

namespace {

// A case listing the spheres given (1 mm spheres unless said otherwise) in a 20 mm wide bed.
CaseParams listed(const std::vector<Vec3>& centres, double diameter = 1e-3) {
  CaseParams p;
  p.geometry.width = 0.02;
  p.geometry.height = 0.05;
  p.insertion.kind = InsertionKind::kExplicit;
  for (const Vec3& x : centres) {
    hotbed::params::ExplicitParticle s;
    s.position = x;
    s.diameter = diameter;
    p.insertion.particles.push_back(s);
  }
  return p;
}

std::string refusal(const CaseParams& p) {
  ParticleStore store;
  store.resize(3);
  const auto status = hotbed::particles::insert_particles(p, store);
  EXPECT_FALSE(status.ok());
  EXPECT_EQ(store.size(), 3u) << "a refused list leaves the store as it was";
  if (status.ok()) return {};
  EXPECT_FALSE(status.error().fields.empty()) << status.error().message;
  return status.error().message;
}

std::filesystem::path write_csv(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(PlacementCheck, ExplicitSpheresOutsideTheBedOrThroughItsWallsAreRefused) {
  const std::string far = refusal(listed({Vec3(1.0, 0.0005, 0.01)}));
  EXPECT_TRUE(contains(far, "particles.explicit_particles[0]")) << far;
  EXPECT_TRUE(contains(far, "centre x = 1 m is outside the bed")) << far;

  const std::string below = refusal(listed({Vec3(0.01, 0.0005, 0.01), Vec3(0.01, 0.0005, -0.5)}));
  EXPECT_TRUE(contains(below, "particles.explicit_particles[1]")) << below;
  EXPECT_TRUE(contains(below, "centre z = -0.5 m")) << below;

  const std::string fat = refusal(listed({Vec3(0.01, 0.0005, 0.01)}, 5e-3));
  EXPECT_TRUE(contains(fat, "diameter 0.005 m does not fit between the front and back plates"))
      << fat;

  // Half way into the distributor: 0.25 mm, far beyond 1 % of 1 mm.
  const std::string sunk = refusal(listed({Vec3(0.01, 0.0005, 0.00025)}));
  EXPECT_TRUE(contains(sunk, "overlaps the distributor z = 0 by 0.00025 m")) << sunk;

  const std::string above = refusal(listed({Vec3(0.01, 0.0005, 0.06)}));
  EXPECT_TRUE(contains(above, "below the outlet")) << above;
}

TEST(PlacementCheck, OverlapsBeyondTheToleranceAreRefusedAndSmallOnesPass) {
  // 0.5 % of the diameter: allowed (a settled bed overlaps a little).
  ParticleStore store;
  EXPECT_TRUE(hotbed::particles::insert_particles(
                  listed({Vec3(0.01, 0.0005, 0.01), Vec3(0.01, 0.0005, 0.011 - 5e-6)}), store)
                  .ok());
  // 10 %: refused, naming both spheres.
  const std::string text = refusal(listed(
      {Vec3(0.01, 0.0005, 0.01), Vec3(0.005, 0.0005, 0.01), Vec3(0.01, 0.0005, 0.011 - 1e-4)}));
  EXPECT_TRUE(contains(
      text, "particles.explicit_particles[2]: overlaps particles.explicit_particles[0] by"))
      << text;
  // Walls that do not exist are not in the way.
  CaseParams open = listed({Vec3(0.0, 0.0005, 0.01)});
  open.geometry.walls.x_low = false;
  EXPECT_TRUE(hotbed::particles::insert_particles(open, store).ok());
}

TEST(PlacementCheck, FileProblemsNameTheFileAndTheLine) {
  CaseParams p = listed({});
  p.insertion.kind = InsertionKind::kFile;
  // Line 1 header, line 2 a comment, line 3 a good sphere, line 4 one at x = 1 m.
  p.insertion.file =
      write_csv("hotbed_placement_far.csv",
                "x,y,z,diameter\n# far away\n0.01,0.0005,0.01,0.001\n1.0,0.0005,0.01,0.001\n")
          .string();
  const std::string far = refusal(p);
  EXPECT_TRUE(contains(far, "hotbed_placement_far.csv line 4 (particle id 2)")) << far;
  EXPECT_TRUE(contains(far, "outside the bed")) << far;

  p.insertion.file = write_csv("hotbed_placement_empty.csv", "x,y,z,diameter\n").string();
  const std::string empty = refusal(p);
  EXPECT_TRUE(contains(empty, "hotbed_placement_empty.csv holds no sphere")) << empty;

  p.insertion.file = write_csv("hotbed_placement_overlap.csv",
                               "x,y,z,diameter\n0.01,0.0005,0.01,0.001\n0.01,0.0005,0.0105,0.001\n")
                         .string();
  const std::string overlap = refusal(p);
  EXPECT_TRUE(contains(overlap, "line 3 (particle id 2): overlaps")) << overlap;
  EXPECT_TRUE(contains(overlap, "line 2 (particle id 1)")) << overlap;
}
