#include <gtest/gtest.h>

#include "mapnbv/common/config_reader.h"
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
