#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "mapnbv/evaluation/mission_runner.h"
#include "mapnbv/sim/mesh_io.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
MissionConfig boxMission(const std::string& name) {
  const std::string dir = test::tempDir(name);
  // An L-shaped building of two boxes: no single view sees it all.
  TriangleMesh m = test::box({-4, -1, 0}, {4, 1, 3});
  m.append(test::box({2, 1, 0}, {4, 5, 3}));
  writeObj(dir + "/l.obj", m);
  MissionConfig c;
  c.sim.scene.target.mesh = dir + "/l.obj";
  c.sim.scene.target.placement.anchor = "origin";
  c.sim.scene.ground_truth.samples = 3000;
  c.sim.camera.width = 120;
  c.sim.camera.height = 90;
  c.sim.motion_mode = "teleport";
  c.sim.num_robots = 2;
  c.sim.seed = 2;
  c.fusion.object_size = 0.0;  // from the scene
  c.strategy.predictor.type = "principal_symmetry";
  c.strategy.planner.distance = "euclidean";
  c.strategy.planner.visibility.type = "zbuffer";  // fast; HPR is covered by the planning tests
  c.stopping.max_iterations = 8;
  return c;
}
}  // namespace

TEST(MissionRunner, TwoRobotsCoordinateAndTheReconstructionImproves) {
  MissionRunner runner(boxMission("runner_two"));
  const auto records = runner.run();
  ASSERT_FALSE(records.empty());
  const auto& first = records.front().team;
  const auto& last = records.back().team;
  EXPECT_GT(last.coverage, first.coverage);
  EXPECT_LT(last.cd_l2, first.cd_l2);
  int rounds = 0, stopped = 0;
  for (const auto& r : records) {
    rounds = std::max(rounds, r.round + 1);
    stopped += r.status == "stopped";
    EXPECT_EQ(r.subgraph_size, 2);
  }
  EXPECT_EQ(stopped, 2);  // both robots reach the stopping rule
  EXPECT_LE(rounds, 9);
  // Sequential greedy with claims: in a round both robots chose, they chose different views.
  for (const auto& a : records)
    for (const auto& b : records)
      if (a.round == b.round && a.robot == 0 && b.robot == 1 && a.status == "chosen" && b.status == "chosen")
        EXPECT_NE(a.view_index, b.view_index) << "round " << a.round;
}

TEST(MissionRunner, OutOfRangeRobotsPlanAlone) {
  MissionConfig c = boxMission("runner_alone");
  c.comm_range = 0.5;  // the random start puts them 1 m apart
  c.sim.start_spacing = 1.0;
  MissionRunner runner(c);
  const auto records = runner.run();
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(records.front().subgraph_size, 1);
}

TEST(MissionRunner, SameSeedSameMission) {
  const auto a = MissionRunner(boxMission("runner_seed_a")).run();
  const auto b = MissionRunner(boxMission("runner_seed_b")).run();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].view_index, b[i].view_index);
    EXPECT_EQ(a[i].gain, b[i].gain);
  }
}

// Every registered team strategy runs a mission on the tiny scene to the stopping rule, with the
// sharing and coordination its name says.
class EveryStrategy : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryStrategy, RunsToTheStoppingRuleAndSharesAsItsNameSays) {
  MissionConfig c = boxMission("strategy_" + GetParam());
  c.strategy.type = GetParam();
  c.sim.num_robots = 3;
  c.stopping.max_iterations = 5;
  MissionRunner runner(c);
  const auto records = runner.run();
  ASSERT_FALSE(records.empty());
  const ObservationSharing sharing = runner.strategy().sharing();
  std::map<int, bool> stopped;
  int chosen = 0;
  for (const auto& r : records) {
    stopped[r.robot] = stopped[r.robot] || r.status == "stopped";
    chosen += r.status == "chosen";
    EXPECT_EQ(r.subgraph_size, sharing == ObservationSharing::kNone ? 1 : 3) << r.robot << " round " << r.round;
    if (r.status == "chosen") {
      EXPECT_GE(r.view_index, 0);
      EXPECT_TRUE(r.view.allFinite());
    }
  }
  EXPECT_EQ(stopped.size(), 3u);
  for (const auto& kv : stopped) EXPECT_TRUE(kv.second) << "robot " << kv.first << " never stopped";
  EXPECT_GT(chosen, 0);
  EXPECT_GT(records.back().team.coverage, 0.5);
  // Shared observations: with sharing everyone knows the team's points; alone, only its own.
  const std::size_t team_points = records.back().team.points_seen;
  std::size_t bytes = 0;
  for (const auto& r : records) bytes += r.bytes_sent;
  if (sharing == ObservationSharing::kNone) {
    EXPECT_EQ(bytes, 0u);
    std::size_t largest = 0;
    for (int i = 0; i < 3; ++i) largest = std::max(largest, runner.fusion(i).pointsSeen());
    EXPECT_LE(largest, team_points);
  } else {
    EXPECT_GT(bytes, 0u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(runner.fusion(i).pointsSeen(), runner.fusion(0).pointsSeen());
  }
  // Views chosen in the same round by different robots are different places.
  for (const auto& a : records)
    for (const auto& b : records)
      if (a.round == b.round && a.robot < b.robot && a.status == "chosen" && b.status == "chosen")
        EXPECT_GT((a.view - b.view).norm(), 1e-3) << GetParam() << " round " << a.round;
}

INSTANTIATE_TEST_SUITE_P(Strategies, EveryStrategy,
                         ::testing::Values("map_nbv", "io_ip", "centralized_greedy", "centralized_optimal", "frontier",
                                           "oracle", "random"));

TEST(MissionRunner, StrategyRegistryKnowsEveryStrategyAndRejectsTypos) {
  const auto types = TeamStrategy::types();
  for (const char* t : {"map_nbv", "io_ip", "centralized_greedy", "centralized_optimal", "frontier", "oracle", "random"})
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
  MissionConfig c = boxMission("strategy_typo");
  c.strategy.type = "map-nbv";
  try {
    MissionRunner runner(c);
    FAIL() << "a misspelt strategy type was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("map_nbv"), std::string::npos) << e.what();  // lists the known types
  }
}

TEST(MissionRunner, CentralizedOptimalSeesAtLeastAsMuchAsGreedyInItsFirstRound) {
  // Same start, same central fusion: the exact assignment's first round cannot see less of the
  // prediction than the greedy one; what it does see shows up in the team's points.
  auto first_round_points = [](const std::string& type) {
    MissionConfig c = boxMission("first_round_" + type);
    c.strategy.type = type;
    c.sim.num_robots = 3;
    c.strategy.planner.lambda = 1.0;  // greedy on gain alone, as the assignment
    MissionRunner runner(c);
    const auto records = runner.run();
    return records.front().team.points_seen;
  };
  const auto optimal = first_round_points("centralized_optimal");
  const auto greedy = first_round_points("centralized_greedy");
  EXPECT_GE(optimal + optimal / 20, greedy);  // points seen follow the predicted gain up to noise
}
