// The dashboard's bed pictures (the engine's sim/bed_picture.h, the server's board): a
// snapshot's spheres with the size of their bodies, as the JSON the page draws (mm and K), each
// job's newest one kept and the oldest jobs forgotten.
#include <gtest/gtest.h>

#include <string>

#include "hotbed/sim/bed_picture.h"
#include "server/stream/bed_picture_board.h"

using namespace hotbed;

namespace {

// Three free spheres and a body of two.
particles::ParticleStore spheres() {
  particles::ParticleStore p;
  for (int i = 0; i < 5; ++i)
    p.add(Vec3(0.001 * (i + 1), 5e-4, 0.002 * (i + 1)), Vec3::Zero(), Vec3::Zero(), 5e-4, 920,
          368.15 + i, 0);
  p.body[1] = p.body[3] = 0;
  return p;
}

}  // namespace

TEST(BedPicture, EverySphereWithTheSizeOfItsBody) {
  const sim::BedPicture picture = sim::bed_picture(spheres(), 2.5, 0.06, 0.24);
  ASSERT_EQ(picture.x.size(), 5u);
  EXPECT_EQ(picture.body_size, (std::vector<std::int32_t>{1, 2, 1, 2, 1}));
  EXPECT_FLOAT_EQ(picture.z[4], 0.010f);
  EXPECT_FLOAT_EQ(picture.temperature[2], 370.15f);
  EXPECT_EQ(picture.width, 0.06);
}

TEST(BedPicture, AsJsonInMillimetresAndKelvin) {
  const std::string json = server::bed_picture_json(sim::bed_picture(spheres(), 2.5, 0.06, 0.24));
  EXPECT_NE(json.find("\"time_s\": 2.5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"width_mm\": 60"), std::string::npos) << json;
  EXPECT_NE(json.find("\"height_mm\": 240"), std::string::npos) << json;
  EXPECT_NE(json.find("\"x\": [1.000,2.000,3.000,4.000,5.000]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"r\": [0.5000,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"t\": [368.15,369.15,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"size\": [1,2,1,2,1]"), std::string::npos) << json;
}

TEST(BedPictureBoard, KeepsEachJobsNewestAndForgetsTheOldestJobs) {
  server::BedPictureBoard board;
  EXPECT_EQ(board.get("j-a"), nullptr);
  board.put("j-a", sim::bed_picture(spheres(), 1.0, 0.06, 0.24));
  board.put("j-a", sim::bed_picture(spheres(), 2.0, 0.06, 0.24));
  ASSERT_NE(board.get("j-a"), nullptr);
  EXPECT_NE(board.get("j-a")->find("\"time_s\": 2,"), std::string::npos) << "the newest";
  for (std::size_t k = 0; k < server::BedPictureBoard::kJobs; ++k)
    board.put("j-" + std::to_string(k), sim::bed_picture(spheres(), 1.0, 0.06, 0.24));
  EXPECT_EQ(board.get("j-a"), nullptr) << "the oldest job's picture gave way";
  EXPECT_NE(board.get("j-0"), nullptr);
}
