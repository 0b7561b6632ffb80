#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mapnbv/common/errors.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/robot_state_store.h"

using namespace mapnbv_ros;
namespace fs = std::filesystem;

namespace {
mapnbv_msgs::Observation observation(std::uint64_t seq, int points) {
  mapnbv_msgs::Observation o;
  o.header.frame_id = "world";
  o.robot_id = 3;
  o.sequence = seq;
  mapnbv::PointCloud pc;
  for (int i = 0; i < points; ++i) pc.emplace_back(i, 2.0f * i, 0.5f);
  o.object_cloud = toPointCloud2(pc, "world", ros::Time(1, 0));
  return o;
}

std::string tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mapnbv_store_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d.string();
}
}  // namespace

TEST(RobotStateStore, ObservationsSurviveAReopen) {
  const std::string dir = tempDir("reopen") + "/robot_3";  // nested: created
  {
    RobotStateStore s(dir);
    EXPECT_TRUE(s.loadObservations().observations.empty());
    s.appendObservation(observation(0, 10));
    s.appendObservation(observation(1, 20));
  }
  RobotStateStore s(dir);
  const auto loaded = s.loadObservations();
  ASSERT_EQ(loaded.observations.size(), 2u);
  EXPECT_EQ(loaded.bytes_dropped, 0u);
  EXPECT_EQ(loaded.observations[1]->sequence, 1u);
  EXPECT_EQ(loaded.observations[1]->robot_id, 3u);
  EXPECT_EQ(fromPointCloud2(loaded.observations[1]->object_cloud, "x").size(), 20u);
  fs::remove_all(fs::path(dir).parent_path());
}

TEST(RobotStateStore, ATruncatedTailKeepsTheCompleteRecords) {
  const std::string dir = tempDir("truncated");
  RobotStateStore s(dir);
  for (int k = 0; k < 3; ++k) s.appendObservation(observation(k, 50));
  const std::string file = dir + "/observations.bin";
  const auto size = fs::file_size(file);
  fs::resize_file(file, size - 17);  // a crash in the middle of the third append
  auto loaded = s.loadObservations();
  ASSERT_EQ(loaded.observations.size(), 2u);
  EXPECT_GT(loaded.bytes_dropped, 0u);
  // A corrupt length (garbage appended) is not a record either.
  { std::ofstream(file, std::ios::binary | std::ios::trunc) << "\xff\xff\xff\x7fgarbage"; }
  loaded = s.loadObservations();
  EXPECT_TRUE(loaded.observations.empty());
  EXPECT_EQ(loaded.bytes_dropped, 11u);
  fs::remove_all(dir);
}

TEST(RobotStateStore, TextStateIsReplacedWholeAndBadFoldersAreNamed) {
  const std::string dir = tempDir("text");
  RobotStateStore s(dir);
  EXPECT_EQ(s.loadText("planner.yaml"), "");
  s.saveText("planner.yaml", "round: 3\n");
  s.saveText("planner.yaml", "round: 4\n");
  EXPECT_EQ(s.loadText("planner.yaml"), "round: 4\n");
  EXPECT_FALSE(fs::exists(dir + "/planner.yaml.tmp"));
  { std::ofstream(dir + "/a_file") << "x"; }
  try {
    RobotStateStore bad(dir + "/a_file/sub");
    FAIL() << "a folder under a file was accepted";
  } catch (const mapnbv::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a_file/sub"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
