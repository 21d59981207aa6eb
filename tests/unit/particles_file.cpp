// Particle files: the bench's LAMMPS data files read exactly, malformed lines reported with
// file, line and value, CSV written and read back without change.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "hotbed/particles/lammps_data.h"
#include "hotbed/particles/particle_csv.h"
#include "hotbed/particles/particle_file.h"
#include "hotbed/particles/particle_store.h"

using hotbed::Vec3;
using hotbed::particles::FileParticle;
using hotbed::particles::ParticleFile;
using hotbed::particles::ParticleFileFormat;

namespace {

const std::string kBench = std::string(HOTBED_SOURCE_DIR) + "/tests/data/";

std::map<double, int> count_by_diameter(const ParticleFile& file) {
  std::map<double, int> counts;
  for (const FileParticle& p : file.particles) ++counts[p.diameter];
  return counts;
}

hotbed::Result<ParticleFile> read_lammps_text(const std::string& text) {
  std::istringstream in(text);
  return hotbed::particles::read_lammps_data(in, "test.data");
}

hotbed::Result<ParticleFile> read_csv_text(const std::string& text) {
  std::istringstream in(text);
  return hotbed::particles::read_particle_csv(in, "test.csv");
}

/// A small valid data file, lines[k - 1] being line k: the atoms are lines 10 and 11, the
/// velocities lines 15 and 16.
std::string small_data(const std::string& atom_line_2 = "1 1 0.001 920 0.01 0.0005 0.02",
                       const std::string& velocity_line_2 = "1 1 2 3 4 5 6") {
  const std::vector<std::string> lines = {"title",
                                          "",
                                          "2 atoms",
                                          "2 atom types",
                                          "0 0.06 xlo xhi",
                                          "0 0.001 ylo yhi",
                                          "0 0.24 zlo zhi",
                                          "",
                                          "Atoms # sphere",
                                          "2 2 0.0008 900 0.03 0.0004 0.05",
                                          atom_line_2,
                                          "",
                                          "Velocities",
                                          "",
                                          "2 -1 -2 -3 -4 -5 -6",
                                          velocity_line_2};
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("hotbed_particles_file_" +
          std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" + name);
}

}  // namespace

TEST(LammpsData, ReadsTheBenchFill) {
  const auto file = hotbed::particles::read_particle_file(kBench + "fill.data");
  ASSERT_TRUE(file.ok()) << file.error().to_string();
  EXPECT_EQ(file->format, ParticleFileFormat::kLammpsData);
  ASSERT_EQ(file->particles.size(), 5000u);
  const auto counts = count_by_diameter(*file);
  ASSERT_EQ(counts.size(), 2u);
  EXPECT_EQ(counts.at(0.001), 2500);
  EXPECT_EQ(counts.at(0.0008), 2500);
  EXPECT_EQ(file->atom_types, 3);
  EXPECT_FALSE(file->has_velocities);
  ASSERT_TRUE(file->box_low && file->box_high);
  EXPECT_EQ(*file->box_low, Vec3(0.0, 0.0, 0.0));
  EXPECT_EQ(*file->box_high, Vec3(0.06, 0.001, 0.24));

  // Line 11: "1 1 0.001 920 3.2685455456e-02 5.0000000000e-04 2.1672961865e-01".
  const FileParticle& first = file->particles.front();
  EXPECT_EQ(first.id, 1);
  EXPECT_EQ(first.type, 1);
  EXPECT_EQ(first.diameter, 0.001);
  ASSERT_TRUE(first.density.has_value());
  EXPECT_EQ(*first.density, 920.0);
  EXPECT_EQ(first.position, Vec3(3.2685455456e-02, 5.0000000000e-04, 2.1672961865e-01));
  EXPECT_EQ(first.velocity, Vec3::Zero());
  EXPECT_EQ(first.angular_velocity, Vec3::Zero());
  EXPECT_FALSE(first.material.has_value());
  EXPECT_FALSE(first.temperature.has_value());

  const FileParticle& last = file->particles.back();
  EXPECT_EQ(last.id, 5000);
  EXPECT_EQ(last.type, 2);
  EXPECT_EQ(last.position, Vec3(6.8326332686e-03, 4.0595975340e-04, 7.5482964712e-03));
}

TEST(LammpsData, ReadsTheBenchPackedBedInIdOrderWithVelocities) {
  const auto file = hotbed::particles::read_particle_file(kBench + "packed.data");
  ASSERT_TRUE(file.ok()) << file.error().to_string();
  ASSERT_EQ(file->particles.size(), 5000u);
  const auto counts = count_by_diameter(*file);
  ASSERT_EQ(counts.size(), 2u);
  EXPECT_EQ(counts.at(0.001), 2500);
  EXPECT_EQ(counts.at(0.0008), 2500);
  EXPECT_TRUE(file->has_velocities);
  for (std::size_t i = 0; i < file->particles.size(); ++i) {
    ASSERT_EQ(file->particles[i].id, static_cast<std::int64_t>(i) + 1);
  }

  // Atom id 1 (with image flags 0 0 0) and its Velocities line.
  const FileParticle& first = file->particles.front();
  EXPECT_EQ(first.type, 1);
  EXPECT_EQ(first.diameter, 0.001);
  EXPECT_EQ(*first.density, 920.0);
  EXPECT_EQ(first.position, Vec3(0.03401251960048986, 0.0005000008901912688, 0.05799108652924121));
  EXPECT_EQ(first.velocity,
            Vec3(-5.07412834561275e-05, -1.5158752853651619e-05, -1.87034978928514e-06));
  EXPECT_EQ(first.angular_velocity,
            Vec3(-0.015026991387055249, 0.20700944977721528, -0.09981319349225443));

  // The first Atoms and Velocities lines of the file: id 2879.
  const FileParticle& p = file->particles[2878];
  EXPECT_EQ(p.id, 2879);
  EXPECT_EQ(p.type, 2);
  EXPECT_EQ(p.diameter, 0.0008);
  EXPECT_EQ(*p.density, 920.0000000000001);
  EXPECT_EQ(p.position, Vec3(0.0005402321725377817, 0.0005880697562944624, 0.0003996593292741003));
  EXPECT_EQ(p.velocity, Vec3(0.001853267897495302, -0.0008564306384525746, -1.30010549213098e-07));
  EXPECT_EQ(p.angular_velocity, Vec3(2.1397348283497775, 4.630074944025738, -94.35105903752216));
}

TEST(LammpsData, SortsIdsAndAppliesImageFlags) {
  const auto file = read_lammps_text(small_data("1 1 0.001 920 0.01 0.0005 0.02 1 0 -1"));
  ASSERT_TRUE(file.ok()) << file.error().to_string();
  ASSERT_EQ(file->particles.size(), 2u);
  EXPECT_EQ(file->particles[0].id, 1);
  EXPECT_EQ(file->particles[0].position, Vec3(0.01 + 0.06, 0.0005, 0.02 - 0.24));
  EXPECT_EQ(file->particles[0].velocity, Vec3(1, 2, 3));
  EXPECT_EQ(file->particles[0].angular_velocity, Vec3(4, 5, 6));
  EXPECT_EQ(file->particles[1].id, 2);
  EXPECT_EQ(*file->particles[1].density, 900.0);
  EXPECT_EQ(file->particles[1].velocity, Vec3(-1, -2, -3));
}

TEST(LammpsData, MalformedLinesNameFileLineAndValue) {
  struct Case {
    std::string text;
    std::vector<std::string> expected;  // substrings of the message
  };
  const std::vector<Case> cases = {
      {small_data("1 1 abc 920 0.01 0.0005 0.02"), {"test.data:11:", "diameter", "'abc'"}},
      {small_data("1 1 -0.001 920 0.01 0.0005 0.02"), {"test.data:11:", "'-0.001'"}},
      {small_data("1 1 0.001 920 0.01 0.0005"), {"test.data:11:", "7 or 10 columns", "got 6"}},
      {small_data("1 1 0.001 920 0.01 0.0005 0.02x"), {"test.data:11:", "z", "'0.02x'"}},
      {small_data("1 3 0.001 920 0.01 0.0005 0.02"), {"test.data:11:", "type", "'3'"}},
      {small_data("2 1 0.001 920 0.01 0.0005 0.02"), {"test.data:11:", "atom id 2", "line 10"}},
      {small_data("1 1 0.001 920 0.01 0.0005 0.02", "7 1 2 3 4 5 6"),
       {"test.data:16:", "atom id 7"}},
      {small_data("1 1 0.001 920 0.01 0.0005 0.02", "1 1 2 3 4 5 nan"),
       {"test.data:16:", "wz", "'nan'"}},
      {small_data("1 1 0.001 920 0.01 0.0005 0.02", "2 1 2 3 4 5 6"),
       {"test.data:16:", "second velocity", "line 15"}},
  };
  for (const Case& c : cases) {
    const auto file = read_lammps_text(c.text);
    ASSERT_FALSE(file.ok()) << c.text;
    for (const std::string& s : c.expected) {
      EXPECT_NE(file.error().message.find(s), std::string::npos)
          << "'" << s << "' not in: " << file.error().message;
    }
  }
}

TEST(LammpsData, StructuralErrors) {
  std::string text = small_data();
  text.replace(text.find("2 atoms"), 7, "3 atoms");
  auto file = read_lammps_text(text);
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().message.find("test.data:9:"), std::string::npos) << file.error().message;
  EXPECT_NE(file.error().message.find("3 atoms"), std::string::npos) << file.error().message;

  text = small_data();
  text.replace(text.find("# sphere"), 8, "# atomic");
  file = read_lammps_text(text);
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().message.find("test.data:9:"), std::string::npos) << file.error().message;
  EXPECT_NE(file.error().message.find("'atomic'"), std::string::npos) << file.error().message;

  text = small_data();
  text.replace(text.find("2 atom types"), 12, "2 atom typos");
  file = read_lammps_text(text);
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().message.find("test.data:4:"), std::string::npos) << file.error().message;

  file = read_lammps_text("title\n\nAtoms # sphere\n\n");
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().message.find("atoms"), std::string::npos) << file.error().message;
}

TEST(LammpsData, SkipsOtherSectionsCountsAndComments) {
  std::string text = small_data();
  text.insert(text.find("0 0.06 xlo"),
              "0 bonds\n0 bond types\n0 extra special per atom\n0 ellipsoids # none\n"
              "0 0 0 xy xz yz\n");
  text.insert(text.find("Atoms"),
              "Masses\n\n1 1.0\n2 1.0 # light\n\nPair Coeffs # granular\n\n"
              "1 1 hooke 1\n\n");
  const auto file = read_lammps_text(text);
  ASSERT_TRUE(file.ok()) << file.error().to_string();
  EXPECT_EQ(file->particles.size(), 2u);
}

TEST(LammpsData, MissingFileIsAnError) {
  const auto file = hotbed::particles::read_particle_file(kBench + "no_such_file.data");
  ASSERT_FALSE(file.ok());
  EXPECT_NE(file.error().message.find("no_such_file.data"), std::string::npos);
}

TEST(ParticleCsv, RoundTrip) {
  std::vector<FileParticle> particles(3);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    FileParticle& p = particles[i];
    const double s = static_cast<double>(i) + 1.0;
    p.id = static_cast<std::int64_t>(i) + 1;
    p.position = Vec3(0.1 / 3.0 * s, 1e-3 / 7.0, 0.24 - 1e-17 * s);
    p.velocity = Vec3(-1.0 / 3.0, 2e-300, 5e300) * s;
    p.angular_velocity = Vec3(0.0, -0.0, 123.456) * s;
    p.diameter = 0.8e-3 + 1e-19 * s;
    p.density = 920.0000000000001;
    p.material = static_cast<int>(i);
    p.temperature = 368.15 + s / 3.0;
  }
  const std::filesystem::path path = temp_path("round_trip.csv");
  const auto written = hotbed::particles::write_particle_csv(path.string(), particles);
  ASSERT_TRUE(written.ok()) << written.error().to_string();
  const auto file = hotbed::particles::read_particle_file(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(file.ok()) << file.error().to_string();
  EXPECT_EQ(file->format, ParticleFileFormat::kCsv);
  EXPECT_TRUE(file->has_velocities);
  ASSERT_EQ(file->particles.size(), particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const FileParticle& a = particles[i];
    const FileParticle& b = file->particles[i];
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.position, a.position);
    EXPECT_EQ(b.velocity, a.velocity);
    EXPECT_EQ(b.angular_velocity, a.angular_velocity);
    EXPECT_EQ(b.diameter, a.diameter);
    EXPECT_EQ(b.density, a.density);
    EXPECT_EQ(b.material, a.material);
    EXPECT_EQ(b.temperature, a.temperature);
  }
}

TEST(ParticleCsv, RoundTripOfAStore) {
  hotbed::particles::ParticleStore store;
  store.add(Vec3(0.01, 0.0005, 0.02), Vec3(1, 2, 3), Vec3(4, 5, 6), 0.5e-3, 920.0, 380.0, 1);
  store.add(Vec3(0.03, 0.0004, 0.05), Vec3::Zero(), Vec3::Zero(), 0.4e-3, 1000.0, 390.0, 0);
  const auto particles = hotbed::particles::to_file_particles(store);
  std::stringstream text;
  ASSERT_TRUE(hotbed::particles::write_particle_csv(text, particles).ok());
  const auto file = hotbed::particles::read_particle_csv(text, "store.csv");
  ASSERT_TRUE(file.ok()) << file.error().to_string();
  ASSERT_EQ(file->particles.size(), 2u);
  EXPECT_EQ(file->particles[0].position, store.position[0]);
  EXPECT_EQ(file->particles[0].angular_velocity, store.angular_velocity[0]);
  EXPECT_EQ(file->particles[0].diameter, 1e-3);
  EXPECT_EQ(*file->particles[0].material, 1);
  EXPECT_EQ(*file->particles[1].temperature, 390.0);
  EXPECT_NEAR(*file->particles[0].density, 920.0, 1e-12);
  EXPECT_NEAR(*file->particles[1].density, 1000.0, 1e-12);
}

TEST(ParticleCsv, OptionalColumnsAnyOrderAndComments) {
  const auto file = read_csv_text(
      "# a comment\n"
      "Diameter, z ,y,x\n"
      "\n"
      "0.001,0.02,0.0005,0.01\n"
      "# another\n"
      "8e-4,+3e-2,4e-4,0.03\r\n");
  ASSERT_TRUE(file.ok()) << file.error().to_string();
  ASSERT_EQ(file->particles.size(), 2u);
  EXPECT_FALSE(file->has_velocities);
  EXPECT_EQ(file->particles[0].position, Vec3(0.01, 0.0005, 0.02));
  EXPECT_EQ(file->particles[1].position, Vec3(0.03, 4e-4, 3e-2));
  EXPECT_EQ(file->particles[1].diameter, 8e-4);
  EXPECT_EQ(file->particles[1].id, 2);
  EXPECT_FALSE(file->particles[0].density.has_value());
  EXPECT_FALSE(file->particles[0].temperature.has_value());
  EXPECT_FALSE(file->particles[0].material.has_value());
}

TEST(ParticleCsv, ErrorsNameFileLineAndValue) {
  struct Case {
    std::string text;
    std::vector<std::string> expected;
  };
  const std::vector<Case> cases = {
      {"x,y,z,diameter\n1,2,3,0.001\n1,2,3,zero\n", {"test.csv:3:", "diameter", "'zero'"}},
      {"x,y,z,diameter\n1,2,3\n", {"test.csv:2:", "expected 4 fields", "got 3"}},
      {"x,y,z,diameter,material\n1,2,3,0.001,1.5\n", {"test.csv:2:", "material", "'1.5'"}},
      {"x,y,z,diameter,density\n1,2,3,0.001,-920\n", {"test.csv:2:", "density", "'-920'"}},
      {"x,y,z,diameter,colour\n", {"test.csv:1:", "unknown column", "'colour'"}},
      {"\nx,y,z\n1,2,3\n", {"test.csv:2:", "missing column", "'diameter'"}},
      {"x,y,z,x,diameter\n", {"test.csv:1:", "'x'", "repeats"}},
      {"", {"test.csv", "no header"}},
  };
  for (const Case& c : cases) {
    const auto file = read_csv_text(c.text);
    ASSERT_FALSE(file.ok()) << c.text;
    for (const std::string& s : c.expected) {
      EXPECT_NE(file.error().message.find(s), std::string::npos)
          << "'" << s << "' not in: " << file.error().message;
    }
  }
}

TEST(ParticleCsv, WriterRefusesPartlyMissingColumns) {
  std::vector<FileParticle> particles(2);
  particles[0].diameter = particles[1].diameter = 1e-3;
  particles[0].temperature = 370.0;
  std::ostringstream out;
  const auto status = hotbed::particles::write_particle_csv(out, particles);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("temperature"), std::string::npos);
}

TEST(ParticleFile, DetectsCsvByContent) {
  const std::filesystem::path path = temp_path("particles.txt");
  {
    std::ofstream out(path);
    out << "x,y,z,diameter\n0.01,0.0005,0.02,0.001\n";
  }
  const auto format = hotbed::particles::detect_particle_file_format(path.string());
  const auto file = hotbed::particles::read_particle_file(path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(format.ok());
  EXPECT_EQ(*format, ParticleFileFormat::kCsv);
  ASSERT_TRUE(file.ok()) << file.error().to_string();
  EXPECT_EQ(file->particles.size(), 1u);

  const auto lammps = hotbed::particles::detect_particle_file_format(kBench + "fill.data");
  ASSERT_TRUE(lammps.ok());
  EXPECT_EQ(*lammps, ParticleFileFormat::kLammpsData);
}
