#include <gtest/gtest.h>

#include <filesystem>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/planning/candidate_views.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/planning/team_strategy.h"
#include "mapnbv/sim/simulator.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
std::string sceneYaml(const std::string& extra_camera = "", const std::string& extra_top = "") {
  return "seed: 3\nscene:\n  target:\n    mesh: box.obj\n    size: 2.0\ncamera:\n  width: 64\n  height: 48\n" +
         extra_camera + extra_top;
}

std::string errorOf(const std::string& dir, const std::string& yaml) {
  const std::string path = test::writeFile(dir, "sim.yaml", yaml);
  try {
    SimulatorConfig::fromFile(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, ValidFileParsesAndResolvesRelativeMeshPath) {
  const std::string dir = test::tempDir("cfg");
  const SimulatorConfig c = SimulatorConfig::fromFile(test::writeFile(dir, "sim.yaml", sceneYaml()));
  EXPECT_EQ(c.seed, 3u);
  EXPECT_EQ(c.camera.width, 64);
  EXPECT_DOUBLE_EQ(c.camera.hfov_deg, 90.0);  // default
  EXPECT_EQ(c.scene.target.mesh, dir + "/box.obj");
}

TEST(Config, WrongTypeNamesTheKey) {
  const std::string dir = test::tempDir("cfg_type");
  const std::string e = errorOf(dir, sceneYaml("  hfov_deg: wide\n"));
  EXPECT_NE(e.find("camera:hfov_deg"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(Config, UnknownKeyIsRejected) {
  const std::string dir = test::tempDir("cfg_unknown");
  const std::string e = errorOf(dir, sceneYaml("  hfov_degs: 60\n"));
  EXPECT_NE(e.find("camera:hfov_degs"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  const std::string top = errorOf(dir, sceneYaml("", "robtos:\n  count: 2\n"));
  EXPECT_NE(top.find("robtos"), std::string::npos) << top;
}

TEST(Config, RepeatedKeyIsRejected) {
  const std::string dir = test::tempDir("cfg_repeat");
  const std::string e = errorOf(dir, sceneYaml("  width: 32\n"));
  EXPECT_NE(e.find("camera:width"), std::string::npos) << e;
  EXPECT_NE(e.find("more than once"), std::string::npos) << e;
}

TEST(Config, NegativeFovAndBadValuesAreRejected) {
  const std::string dir = test::tempDir("cfg_values");
  EXPECT_NE(errorOf(dir, sceneYaml("  hfov_deg: -30\n")).find("camera:hfov_deg"), std::string::npos);
  EXPECT_NE(errorOf(dir, sceneYaml("", "motion:\n  mode: warp\n")).find("motion:mode"), std::string::npos);
  EXPECT_NE(errorOf(dir, sceneYaml("", "motion:\n  speed: 0\n")).find("motion:speed"), std::string::npos);
  EXPECT_NE(errorOf(dir, sceneYaml("", "robots:\n  initial_poses: [[1, 2, 3]]\n")).find("initial_poses[0]"),
            std::string::npos);
  EXPECT_NE(errorOf(dir, sceneYaml("", "robots:\n  start_standoff: -5\n")).find("robots:start_standoff"),
            std::string::npos);
}

// The stand-off view space's keys are checked like every other.
TEST(Config, StandoffViewSpaceKeysAreChecked) {
  auto errorOfCandidates = [](const std::string& yaml) -> std::string {
    try {
      ConfigReader r(YAML::Load(yaml), "planner.yaml:candidates");
      CandidateViewConfig::fromConfig(r);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(errorOfCandidates("type: standoff\noverlap: 0.5\nstandoff_of_range: 0.4\n"), "");
  EXPECT_NE(errorOfCandidates("type: standoff\noverlap: 1.0\n").find("overlap"), std::string::npos);
  EXPECT_NE(errorOfCandidates("type: standoff\nstandoff_of_range: 1.5\n").find("standoff_of_range"), std::string::npos);
  EXPECT_NE(errorOfCandidates("type: stand_off\n").find("type"), std::string::npos);
}

TEST(Config, WorthAndFallbackKeysAreCheckedInThePlannerAndPerStrategy) {
  // The same keys, read by the planner's YAML and by an experiment's strategy entry: both name
  // the bad key, and a strategy entry changes only the keys it gives.
  auto errors = [](const std::string& yaml) {
    std::vector<std::string> out;
    try {
      ConfigReader r(YAML::Load(yaml), "planner.yaml");
      NbvPlannerConfig::fromConfig(r);
      out.push_back("");
    } catch (const InputError& e) {
      out.push_back(e.what());
    }
    try {
      ConfigReader r(YAML::Load("type: map_nbv\n" + yaml), "benchmark.yaml:strategies[0]");
      TeamStrategyConfig().readStrategyKeys(r);
      out.push_back("");
    } catch (const InputError& e) {
      out.push_back(e.what());
    }
    return out;
  };
  for (const auto& [yaml, key] : std::vector<std::pair<std::string, std::string>>{
           {"fallback: sideways\n", "fallback"},
           {"fallback_min_gain: 1.5\n", "fallback_min_gain"},
           {"min_gain_ratio: -0.1\n", "min_gain_ratio"},
           {"refute_unseen: maybe\n", "refute_unseen"}})
    for (const std::string& e : errors(yaml)) EXPECT_NE(e.find(key), std::string::npos) << yaml << " -> " << e;
  for (const std::string& e : errors("fallback: mirror\nmin_gain_ratio: 0.02\n")) EXPECT_EQ(e, "");
  TeamStrategyConfig t;
  t.planner.lambda = 0.7;
  t.planner.fallback = "none";
  ConfigReader r(YAML::Load("type: io_ip\nmin_gain_ratio: 0.02\n"), "strategy");
  t.readStrategyKeys(r);
  EXPECT_DOUBLE_EQ(t.planner.min_gain_ratio, 0.02);
  EXPECT_EQ(t.planner.fallback, "none");
  EXPECT_DOUBLE_EQ(t.planner.lambda, 0.7);
  // A strategy's own visibility method, at the planner's voxel size; a bad one named.
  t.planner.voxel_size = 0.3;
  ConfigReader v(YAML::Load("type: map_nbv\nvisibility: {type: voxel_surfels, voxel_surfel_radius: 1.2}\n"), "strategy");
  t.readStrategyKeys(v);
  EXPECT_EQ(t.planner.visibility.type, "voxel_surfels");
  EXPECT_DOUBLE_EQ(t.planner.visibility.voxel_surfel_radius, 1.2);
  EXPECT_DOUBLE_EQ(t.planner.visibility.point_spacing, 0.3);
  ConfigReader bad(YAML::Load("type: map_nbv\nvisibility: {type: raytrace}\n"), "strategy");
  try {
    TeamStrategyConfig().readStrategyKeys(bad);
    ADD_FAILURE() << "visibility type raytrace was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("visibility"), std::string::npos) << e.what();
  }
}

TEST(Config, MissingTargetAndBrokenYaml) {
  const std::string dir = test::tempDir("cfg_missing");
  EXPECT_NE(errorOf(dir, "scene:\n  obstacles: []\n").find("target"), std::string::npos);
  EXPECT_NE(errorOf(dir, "scene: [unclosed\n").find("not valid YAML"), std::string::npos);
  EXPECT_NE(errorOf(dir, "- just\n- a list\n").find("expected a map"), std::string::npos);
  try {
    SimulatorConfig::fromFile(dir + "/nope.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.yaml"), std::string::npos);
  }
}

// Every scene the project ships parses, and its target mesh exists (a typo in a shipped file
// would otherwise surface only when someone runs that experiment).
TEST(Config, ShippedScenesParse) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(MAPNBV_CONFIG_DIR)) {
    const std::string name = e.path().filename().string();
    if (name.size() < 11 || name.compare(name.size() - 11, 11, "_scene.yaml") != 0) continue;
    SCOPED_TRACE(name);
    SimulatorConfig c;
    ASSERT_NO_THROW(c = SimulatorConfig::fromFile(e.path().string()));
    EXPECT_TRUE(std::filesystem::exists(c.scene.target.mesh)) << c.scene.target.mesh;
    ++scenes;
  }
  EXPECT_GE(scenes, 3);  // default, large, hard
}
