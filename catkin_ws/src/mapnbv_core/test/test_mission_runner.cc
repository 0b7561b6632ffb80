#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "mapnbv/common/registry.h"

#include "mapnbv/evaluation/mission_runner.h"
#include "mapnbv/planning/visibility.h"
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

// The batch runner knows the scene's ground; a planner told a lower one would fly under it.
TEST(MissionRunner, APlannerGroundBelowTheScenesIsAnError) {
  MissionConfig c = boxMission("runner_ground");
  c.sim.scene.ground_plane.enabled = true;
  c.sim.scene.ground_plane.height = 0.0;
  c.strategy.planner.candidates.min_height = 0.5;
  EXPECT_NO_THROW(MissionRunner{c});
  c.sim.scene.ground_plane.height = -0.5;  // a planner ground above the scene's only costs views
  EXPECT_NO_THROW(MissionRunner{c});
  c.sim.scene.ground_plane.height = 2.0;
  c.strategy.planner.path.ground_height = 2.0;
  try {
    MissionRunner runner(c);
    ADD_FAILURE() << "a view space under the ground was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner:candidates:ground_height"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scene:ground_plane:height"), std::string::npos) << e.what();
  }
  c.strategy.planner.candidates.ground_height = 2.0;
  c.strategy.planner.path.ground_height = 0.0;
  try {
    MissionRunner runner(c);
    ADD_FAILURE() << "paths under the ground were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner:path_planner:ground_height"), std::string::npos) << e.what();
  }
  c.strategy.planner.path.ground_height = 2.0;
  EXPECT_NO_THROW(MissionRunner{c});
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

// Every visibility method plans a whole mission, the same one twice for a seed (the views are
// evaluated in parallel; the answer must not depend on it). HPR's missions take ~10x longer
// here; the batch-evaluator and ROS scenarios run it (the paper profile's default).
TEST(MissionRunner, EveryVisibilityMethodPlansAMissionTheSameTwice) {
  for (const std::string& type : Registry<VisibilityEstimator>::types()) {
    if (type == "hpr") continue;
    MissionConfig c = boxMission("runner_vis_" + type);
    c.strategy.planner.visibility.type = type;
    const auto a = MissionRunner(c).run();
    ASSERT_FALSE(a.empty()) << type;
    EXPECT_GT(a.back().team.coverage, a.front().team.coverage) << type;
    const auto b = MissionRunner(c).run();
    ASSERT_EQ(a.size(), b.size()) << type;
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].gain, b[i].gain) << type << " record " << i;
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

// A robot that sees nothing of the object (a short-range camera, too far out) holds its position
// and captures again, status no_gain, as the ROS planner does; its team goes on. It used to end
// the whole mission with an error (every FlightGear airliner of benchmark_hard).
TEST(MissionRunner, ARobotThatSeesNothingHoldsAndTheMissionGoesOn) {
  for (const char* type : {"map_nbv", "io_ip", "centralized_greedy", "centralized_optimal", "frontier", "oracle", "random"}) {
    MissionConfig c = boxMission(std::string("blind_") + type);
    c.strategy.type = type;
    c.sim.camera.max_range = 4.0;  // the team starts ~6.5 m from the centre, facing it
    c.stopping.max_iterations = 3;
    c.sim.initial_poses = {{Eigen::Vector3d(0, -20, 1.5), M_PI / 2}, {Eigen::Vector3d(0, -4, 1.5), M_PI / 2}};
    std::vector<RoundRecord> records;
    ASSERT_NO_THROW(records = MissionRunner(c).run()) << type;
    bool far_held = false, near_planned = false;
    for (const auto& r : records) {
      if (r.robot == 0 && r.status == "no_gain" && r.round == 0) far_held = true;
      if (r.robot == 1 && r.round == 0) near_planned = r.robot_points > 0;
    }
    EXPECT_TRUE(near_planned) << type;  // robot 1 sees the L's wall 3 m ahead
    // Robot 0, 20 m out, has seen nothing in round 0 unless it shares robot 1's view (all but io_ip).
    if (std::string(type) == "io_ip") EXPECT_TRUE(far_held) << type;
    EXPECT_FALSE(records.empty()) << type;
    EXPECT_GT(records.back().team.coverage, 0.0) << type;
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

// A prediction with far strays: the observation plus a share of points scattered far out (what
// a network does on an object unlike anything it saw in training).
class FarOutlierPredictor : public Predictor {
 public:
  using Predictor::Predictor;
  RawPrediction predictRaw(const PointCloud& observed) const override {
    RawPrediction r{observed, {}};
    const std::size_t n = static_cast<std::size_t>(share() * observed.size());
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.f, 1.f), d(100.f, 200.f);
    for (std::size_t i = 0; i < n; ++i) {
      const Point dir = upwards() ? Point(0.f, 0.f, 1.f) : Point(u(rng), u(rng), 0.3f * std::abs(u(rng))).normalized();
      r.points.push_back(observed[i % observed.size()] + (upwards() ? 1000.f : d(rng)) * dir);
    }
    return r;
  }
  virtual double share() const { return 0.01; }  // 1%, 100-200 m out in all directions
  virtual bool upwards() const { return false; }
};
class ManyFarOutliersPredictor : public FarOutlierPredictor {
 public:
  using FarOutlierPredictor::FarOutlierPredictor;
  double share() const override { return 0.5; }  // half of them
};
class SkyOutliersPredictor : public FarOutlierPredictor {
 public:
  using FarOutlierPredictor::FarOutlierPredictor;
  double share() const override { return 0.5; }
  bool upwards() const override { return true; }  // 1 km above: the paper's rings land 1 km out
};
MAPNBV_REGISTER(Predictor, FarOutlierPredictor, "test_far_outliers");
MAPNBV_REGISTER(Predictor, ManyFarOutliersPredictor, "test_many_far_outliers");
MAPNBV_REGISTER(Predictor, SkyOutliersPredictor, "test_sky_outliers");

namespace {
// A compact closed blob of 20 m (like a 3-D scan), two robots, the injected prediction.
MissionConfig blobMission(const std::string& name, const std::string& predictor) {
  const std::string dir = test::tempDir(name);
  writeObj(dir + "/blob.obj", test::bumpyBlob(10.f));
  MissionConfig c;
  c.sim.scene.target.mesh = dir + "/blob.obj";
  c.sim.scene.target.placement.size = 20.0;
  c.sim.scene.ground_truth.samples = 4000;
  c.sim.camera.width = 120;
  c.sim.camera.height = 90;
  c.sim.motion_mode = "teleport";
  c.sim.num_robots = 2;
  c.sim.seed = 3;
  c.fusion.object_size = 0.0;
  c.strategy.predictor.type = predictor;
  c.strategy.planner.distance = "euclidean";
  c.strategy.planner.visibility.type = "zbuffer";
  c.stopping.max_iterations = 8;
  return c;
}
double finalCoverage(const MissionConfig& c) {
  const auto records = MissionRunner(c).run();
  return records.back().team.coverage;
}
}  // namespace

TEST(MissionRobustness, StrayPredictedPointsDoNotEndTheMissionOnACompactObject) {
  // The filter drops the strays (extent bound) before the planner sees them.
  EXPECT_GE(finalCoverage(blobMission("blob_filtered", "test_many_far_outliers")), 0.8);
  // Without the filter: placing the views by a percentile of the points, not their maximum,
  // keeps a few strays from throwing every view out; the strays' few voxels of gain count as
  // none, so the planner plans on the fallback prediction.
  MissionConfig few = blobMission("blob_percentile", "test_far_outliers");
  few.strategy.predictor.filter.enabled = false;
  few.strategy.planner.candidates.extent_percentile = 0.95;
  EXPECT_GE(finalCoverage(few), 0.8);
}

TEST(MissionRobustness, FallbackPlansOnTheObservationWhenThePredictionGivesNothing) {
  // Half the prediction 1 km up and the paper's maximum extent: every view lands 1 km out, beyond
  // the camera's range, and no candidate has gain.
  MissionConfig c = blobMission("blob_fallback", "test_sky_outliers");
  c.strategy.predictor.filter.enabled = false;
  c.strategy.planner.candidates.extent_percentile = 1.0;
  c.strategy.planner.fallback = "none";
  const double without = finalCoverage(c);
  EXPECT_LT(without, 0.7) << "the injected prediction should break the mission without a fallback";
  c.strategy.planner.fallback = "far_side";
  // Both triggers: negligible gains and claims too (the struct's), and only where the prediction
  // fails before the claims (config/planner.yaml's).
  for (const bool project_default : {false, true}) {
    SCOPED_TRACE(project_default ? "fallback only where the prediction fails" : "negligible gains and claims too");
    c.strategy.planner.fallback_min_gain = project_default ? 0.0 : 0.01;
    c.strategy.planner.fallback_after_claims = !project_default;
    std::vector<RoundRecord> records = MissionRunner(c).run();
    EXPECT_GE(records.back().team.coverage, 0.8);
    int fallbacks = 0;
    for (const auto& r : records) fallbacks += !r.fallback.empty();
    EXPECT_GT(fallbacks, 0) << "the rescue must be the fallback's, and said";
  }
}

// min_gain_ratio and refute_unseen on the L-shaped building, whose principal-symmetry
// prediction has surface no view shows: with both, the robots drop what their views did not
// show, hold once no view is worth a flight and stop by novelty; without, they chase the
// phantom surface to the round cap, for no more coverage.
TEST(MissionRunner, TheNoveltyStopFollowsTheShareOfTheObjectTheCameraReaches) {
  auto rounds = [](const std::vector<RoundRecord>& rs) {
    int n = 0;
    for (const auto& r : rs) n = std::max(n, r.round + 1);
    return n;
  };
  // A camera that reaches across the object: the rule changes nothing, record for record.
  MissionConfig c = boxMission("runner_share_far");
  const auto paper = MissionRunner(c).run();
  c.stopping.tau_follows_view_share = true;
  const auto share = MissionRunner(c).run();
  ASSERT_EQ(paper.size(), share.size());
  for (std::size_t i = 0; i < paper.size(); ++i) {
    EXPECT_EQ(paper[i].status, share[i].status) << i;
    EXPECT_EQ(paper[i].view_index, share[i].view_index) << i;
  }
  // A camera whose range is under the object's extent (8 m): the runner hands the rule its range
  // and the fused cloud's extent, so robots go on past the plain rule's stop and see more (6
  // rounds against 4 when written).
  MissionConfig s = boxMission("runner_share_near");
  s.sim.camera.max_range = 7.0;
  s.stopping.max_iterations = 10;
  s.stopping.tau = 0.8;  // tau' = 1 - 0.2 x (7 / ~8)^2: about 0.85
  const auto stops_early = MissionRunner(s).run();
  s.stopping.tau_follows_view_share = true;
  const auto goes_on = MissionRunner(s).run();
  EXPECT_GT(rounds(goes_on), rounds(stops_early));
  EXPECT_GT(goes_on.back().team.points_seen, stops_early.back().team.points_seen);
}

TEST(MissionRunner, RefutedPhantomsAndCrumbsEndTheMissionSooner) {
  MissionConfig c = boxMission("runner_min_gain");
  // The chase must reach max_iterations on its phantoms, not stop by novelty: its last rounds
  // add 0.5-1.2% each, so tau 0.99 stopped it after 6 rounds on a fresh machine of 2026-12-24
  // (the core library that had passed fails there too: the machine differs, e.g. its CPU, by whose
  // features Embree picks its kernels, or the system libraries); at 0.999
  // only rounds that add (almost) nothing stop it.
  c.stopping.tau = 0.999;
  c.stopping.max_iterations = 10;
  const auto chase = MissionRunner(c).run();
  c.strategy.planner.min_gain_ratio = 0.02;
  c.strategy.planner.refute_unseen = true;
  const auto smart = MissionRunner(c).run();
  auto rounds = [](const std::vector<RoundRecord>& rs) {
    int n = 0;
    for (const auto& r : rs) n = std::max(n, r.round + 1);
    return n;
  };
  EXPECT_EQ(rounds(chase), c.stopping.max_iterations + 1);
  EXPECT_LT(rounds(smart), rounds(chase) - 1);
  EXPECT_GE(smart.back().team.coverage, chase.back().team.coverage - 0.01);
  int holds = 0, stops = 0;
  for (const auto& r : smart) {
    holds += r.status == "no_gain";
    stops += r.status == "stopped";
  }
  EXPECT_GT(holds, 0);
  EXPECT_EQ(stops, 2);
}
