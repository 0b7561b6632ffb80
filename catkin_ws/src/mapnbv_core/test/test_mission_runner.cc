#include <gtest/gtest.h>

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
  c.predictor.type = "principal_symmetry";
  c.planner.distance = "euclidean";
  c.planner.visibility.type = "zbuffer";  // fast; HPR is covered by the planning tests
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
