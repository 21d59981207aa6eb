// The dashboard's bed pictures (server/stream/): the JSON the page draws (mm and K, no NaN),
// each job's newest picture kept, and the jobs that sent one least recently forgotten first.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "server/stream/bed_picture_board.h"
#include "server/stream/bed_picture_json.h"

using namespace hotbed;

namespace {

sim::BedPicture picture(double time) {
  sim::BedPicture p;
  p.time = time;
  p.width = 0.06;
  p.height = 0.24;
  for (int i = 0; i < 5; ++i) {
    p.x.push_back(0.001f * (i + 1));
    p.z.push_back(0.002f * (i + 1));
    p.radius.push_back(5e-4f);
    p.temperature.push_back(368.15f + i);
    p.body_size.push_back(i % 2 ? 2 : 1);
  }
  return p;
}

}  // namespace

TEST(BedPictureJson, InMillimetresAndKelvin) {
  const std::string json = server::bed_picture_json(picture(2.5));
  EXPECT_NE(json.find("\"time_s\": 2.5"), std::string::npos) << json;
  EXPECT_NE(json.find("\"width_mm\": 60"), std::string::npos) << json;
  EXPECT_NE(json.find("\"height_mm\": 240"), std::string::npos) << json;
  EXPECT_NE(json.find("\"x\": [1.000,2.000,3.000,4.000,5.000]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"r\": [0.5000,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"t\": [368.15,369.15,"), std::string::npos) << json;
  EXPECT_NE(json.find("\"size\": [1,2,1,2,1]"), std::string::npos) << json;
}

TEST(BedPictureJson, ANonFiniteValueIsNull) {
  auto p = picture(1.0);
  p.temperature[1] = std::nanf("");
  EXPECT_NE(server::bed_picture_json(p).find("\"t\": [368.15,null,"), std::string::npos);
}

TEST(BedPictureBoard, KeepsEachJobsNewestAndForgetsTheLeastRecent) {
  server::BedPictureBoard board;
  EXPECT_EQ(board.get("j-a"), nullptr);
  board.put("j-a", picture(1.0));
  board.put("j-a", picture(2.0));
  ASSERT_NE(board.get("j-a"), nullptr);
  EXPECT_NE(board.get("j-a")->find("\"time_s\": 2,"), std::string::npos) << "the newest";
  board.put("j-b", picture(1.0));
  for (std::size_t k = 0; k + 2 < server::BedPictureBoard::kJobs; ++k)
    board.put("j-" + std::to_string(k), picture(1.0));
  board.put("j-a", picture(3.0));  // j-a sent one again: j-b is now the least recent
  board.put("j-last", picture(1.0));
  EXPECT_NE(board.get("j-a"), nullptr);
  EXPECT_EQ(board.get("j-b"), nullptr) << "the least recent gave way";
  EXPECT_NE(board.get("j-0"), nullptr);
  EXPECT_NE(board.get("j-last"), nullptr);
}
