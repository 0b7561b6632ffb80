// Mission-trace reader and viewer: a synthetic trace written here (2 robots, 2 rounds) is read
// back and rendered; the round images show what was known when the round was decided.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "mapnbv/common/errors.h"
#include "mapnbv/mapping/point_cloud_io.h"
#include "mapnbv_viz/image_io.h"
#include "mapnbv_viz/trace.h"

using namespace mapnbv;
using namespace mapnbv::viz;
namespace fs = std::filesystem;

namespace {

// A horizontal square patch of points (seen well from above and from the iso view).
PointCloud patch(const Eigen::Vector3f& centre, float half = 0.15f, float step = 0.005f) {
  PointCloud pts;
  for (float x = -half; x <= half + 1e-6f; x += step)
    for (float y = -half; y <= half + 1e-6f; y += step) pts.push_back(centre + Eigen::Vector3f(x, y, 0.f));
  return pts;
}

// Where each capture's cloud sits (robot 0 at -y, robot 1 at +y; round-0 captures at +x).
const Eigen::Vector3f kR0Initial(-0.3f, -0.5f, 1.0f), kR1Initial(-0.3f, 0.5f, 1.0f), kR0Round0(0.45f, -0.5f, 1.0f),
    kR1Round0(0.45f, 0.5f, 1.0f);

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
}

fs::path writeSyntheticTrace(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mapnbv_viz_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "captures");
  fs::create_directories(dir / "predictions");
  writeFile(dir / "trace.yaml",
            "# synthetic\nobject: {id: box, mesh: box.obj}\nstrategy: map_nbv\nteam_size: 2\nseed: 3\n"
            "voxel_size: 0.05\nobject_min: [-1, -1, 0]\nobject_max: [1, 1, 1]\nground_height: 0\nrounds: 2\n");
  writePly((dir / "captures/r0_c0.ply").string(), patch(kR0Initial));
  writePly((dir / "captures/r1_c0.ply").string(), patch(kR1Initial));
  writePly((dir / "captures/r0_c1.ply").string(), patch(kR0Round0));
  writePly((dir / "captures/r1_c1.ply").string(), patch(kR1Round0));
  writeFile(dir / "captures.csv",
            "robot_id,round,sequence,x,y,z,yaw,points,file\n"
            "0,-1,0,0,-2.5,1,1.5708,3721,captures/r0_c0.ply\n"
            "1,-1,0,0,2.5,1,-1.5708,3721,captures/r1_c0.ply\n"
            "0,0,1,2.5,-1,1,3.1416,3721,captures/r0_c1.ply\n"
            "1,0,1,2.5,1,1,3.1416,3721,captures/r1_c1.ply\n");
  writePly((dir / "predictions/round_0_r0.ply").string(), patch({0.f, 0.f, 0.3f}, 0.8f, 0.05f));
  writeFile(dir / "predictions.csv", "robot_id,round,points,file\n0,0,1089,predictions/round_0_r0.ply\n");
  // Candidates on a ring of radius 2.5 at z = 1; both robots score the same views each round.
  std::ostringstream cand;
  cand << "robot_id,round,index,x,y,z,yaw,pitch,gain,feasible,chosen\n";
  for (int round = 0; round < 2; ++round)
    for (int robot = 0; robot < 2; ++robot)
      for (int k = 0; k < 8; ++k) {
        const double a = k * M_PI / 4;
        const int chosen = (round == 0 && ((robot == 0 && k == 7) || (robot == 1 && k == 1))) ? 1 : 0;
        cand << robot << "," << round << "," << k << "," << 2.5 * std::cos(a) << "," << 2.5 * std::sin(a) << ",1,"
             << a + M_PI << ",0.2," << (k * 10 + robot) << "," << (k == 4 ? 0 : 1) << "," << chosen << "\n";
      }
  writeFile(dir / "candidates.csv", cand.str());
  // Round 0: robot 0 from (0,-2.5) to (2.5,-1), robot 1 from (0,2.5) to (2.5,1); round 1: short hops.
  writeFile(dir / "paths.csv",
            "robot_id,round,k,x,y,z\n"
            "0,0,1,1.5,-2.2,1\n0,0,0,0,-2.5,1\n0,0,2,2.5,-1,1\n"  // k out of order on purpose
            "1,0,0,0,2.5,1\n1,0,1,1.5,2.2,1\n1,0,2,2.5,1,1\n"
            "0,1,0,2.5,-1,1\n0,1,1,2.4,-0.2,1.2\n"
            "1,1,0,2.5,1,1\n1,1,1,2.4,0.2,1.2\n");
  writePly((dir / "ground_truth.ply").string(), patch({0.f, 0.f, 1.0f}, 0.9f, 0.05f));
  return dir;
}

int countColour(const cv::Mat& img, const cv::Point2d& at, int half, const Rgb& c, int tol = 10) {
  const cv::Vec3b want = c.bgrBytes();
  int n = 0;
  for (int dy = -half; dy <= half; ++dy)
    for (int dx = -half; dx <= half; ++dx) {
      const int x = static_cast<int>(at.x) + dx, y = static_cast<int>(at.y) + dy;
      if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) continue;
      const cv::Vec3b px = img.at<cv::Vec3b>(y, x);
      if (std::abs(px[0] - want[0]) <= tol && std::abs(px[1] - want[1]) <= tol && std::abs(px[2] - want[2]) <= tol) ++n;
    }
  return n;
}

cv::Point2d toCv(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

// MAPNBV_VIZ_KEEP_TEST_OUTPUT=1 keeps the synthetic traces and images (to look at them).
void cleanUp(const fs::path& dir) {
  if (!std::getenv("MAPNBV_VIZ_KEEP_TEST_OUTPUT")) fs::remove_all(dir);
}

}  // namespace

TEST(MissionTrace, ReadsEveryFileByColumnName) {
  const fs::path dir = writeSyntheticTrace("read");
  const MissionTrace t = readMissionTrace(dir.string());
  EXPECT_EQ(t.info.strategy, "map_nbv");
  EXPECT_EQ(t.info.object_id, "box");
  EXPECT_EQ(t.info.team_size, 2);
  EXPECT_EQ(t.rounds, 2);
  EXPECT_TRUE(t.info.has_ground);
  EXPECT_EQ(t.numRobots(), 2);
  ASSERT_EQ(t.captures.size(), 4u);
  EXPECT_EQ(t.captures[0].round, -1);
  EXPECT_EQ(t.captures[2].cloud.size(), patch(kR0Round0).size());
  EXPECT_TRUE(t.captures[2].cloud.front().isApprox(patch(kR0Round0).front()));
  ASSERT_EQ(t.predictions.size(), 1u);
  EXPECT_EQ(t.candidates.size(), 32u);
  EXPECT_EQ(t.candidates[3].gain, 30.0);
  EXPECT_TRUE(t.candidates[7].chosen);
  EXPECT_NEAR(t.candidates[0].direction().z(), -std::sin(0.2), 1e-12);  // pitch > 0 looks down
  ASSERT_EQ(t.paths.size(), 4u);
  EXPECT_EQ(t.paths[0].robot, 0);
  EXPECT_EQ(t.paths[0].round, 0);
  ASSERT_EQ(t.paths[0].waypoints.size(), 3u);
  EXPECT_TRUE(t.paths[0].waypoints[0].isApprox(Eigen::Vector3d(0, -2.5, 1)));  // sorted by k
  EXPECT_TRUE(t.paths[0].waypoints[1].isApprox(Eigen::Vector3d(1.5, -2.2, 1)));
  EXPECT_TRUE(t.has_ground_truth);
  EXPECT_FALSE(t.ground_truth.empty());
  cleanUp(dir);
}

TEST(MissionTrace, ColumnsAreFoundByNameInAnyOrder) {
  const fs::path dir = writeSyntheticTrace("order");
  writeFile(dir / "paths.csv", "z,y,x,k,round,robot_id\n1,-2.5,0,0,0,0\n1,-1,2.5,1,0,0\n");
  const MissionTrace t = readMissionTrace(dir.string());
  ASSERT_EQ(t.paths.size(), 1u);
  EXPECT_TRUE(t.paths[0].waypoints[1].isApprox(Eigen::Vector3d(2.5, -1, 1)));
  cleanUp(dir);
}

TEST(MissionTrace, MissingFileOrColumnIsAClearError) {
  const fs::path dir = writeSyntheticTrace("errors");
  writeFile(dir / "captures.csv", "robot_id,round,sequence,x,y,z,points,file\n0,-1,0,0,0,1,10,captures/r0_c0.ply\n");
  try {
    readMissionTrace(dir.string());
    FAIL() << "no error for a missing column";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("captures.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'yaw'"), std::string::npos) << e.what();
  }
  writeFile(dir / "captures.csv",
            "robot_id,round,sequence,x,y,z,yaw,points,file\n0,-1,0,0,0,1,0,10,captures/missing.ply\n");
  try {
    readMissionTrace(dir.string());
    FAIL() << "no error for a missing PLY";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.ply"), std::string::npos) << e.what();
  }
  writeFile(dir / "captures.csv", "robot_id,round,sequence,x,y,z,yaw,points,file\n0,-1,0,abc,0,1,0,10,captures/r0_c0.ply\n");
  try {
    readMissionTrace(dir.string());
    FAIL() << "no error for a bad number";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  fs::remove(dir / "captures.csv");
  EXPECT_THROW(readMissionTrace(dir.string()), InputError);
  writeFile(dir / "trace.yaml", "strategy: x\nteam_size: 1\nobject_min: [0, 0, 0]\nobject_max: [1, 1, 1]\n");
  try {
    readMissionTrace(dir.string());
    FAIL() << "no error for a missing key";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trace.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'rounds'"), std::string::npos) << e.what();
  }
  fs::remove(dir / "trace.yaml");
  EXPECT_THROW(readMissionTrace(dir.string()), InputError);
  EXPECT_THROW(readMissionTrace((dir / "nope").string()), InputError);
  cleanUp(dir);
}

TEST(MissionTrace, ParseRoundsAndViews) {
  EXPECT_EQ(parseRounds("0,1,last", 5), (std::vector<int>{0, 1, 4}));
  EXPECT_EQ(parseRounds("last,0,0", 5), (std::vector<int>{0, 4}));
  EXPECT_EQ(parseRounds("all", 3), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(parseRounds("0,1,last", 1, true), (std::vector<int>{0}));
  EXPECT_THROW(parseRounds("7", 3), std::invalid_argument);
  EXPECT_THROW(parseRounds("x", 3), std::invalid_argument);
  EXPECT_EQ(parseViews("iso, top"), (std::vector<ViewKind>{ViewKind::kIso, ViewKind::kTop}));
  EXPECT_THROW(parseViews("iso,bottom"), std::invalid_argument);
}

TEST(TraceRender, WritesAllImagesAndRoundImagesShowTheStateWhenTheRoundIsDecided) {
  const fs::path dir = writeSyntheticTrace("render");
  const fs::path out = dir / "out";
  const MissionTrace t = readMissionTrace(dir.string());
  TraceRenderOptions o;
  o.out_dir = out.string();
  o.rounds = {0, 1};
  o.views = {ViewKind::kIso, ViewKind::kTop};
  o.width = 320;
  o.height = 240;
  std::ostringstream log;
  const std::vector<std::string> written = renderTraceImages(t, o, &log);
  const std::set<std::string> expected = {"round_0_iso.png", "round_1_iso.png", "final_iso.png",  "strip_iso.png",
                                          "round_0_top.png", "round_1_top.png", "final_top.png",  "strip_top.png",
                                          "paths_top.png"};
  std::set<std::string> names;
  for (const auto& p : written) names.insert(fs::path(p).filename().string());
  EXPECT_EQ(names, expected);
  const std::string log_text = log.str();
  EXPECT_EQ(std::count(log_text.begin(), log_text.end(), '\n'), 9) << log_text;
  for (const auto& n : expected) {
    const cv::Mat img = cv::imread((out / n).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << n;
    EXPECT_EQ(img.rows, 240) << n;
    EXPECT_EQ(img.cols, n.rfind("strip", 0) == 0 ? 3 * 320 + 2 * 4 : 320) << n;
  }

  // Round images, top view: where the renderer put things (same camera, below the header band).
  const PanelLayout layout = panelLayout(320, 240, o.style);
  EXPECT_GT(layout.header_px, 0);
  EXPECT_GT(layout.footer_px, 0);
  const auto at = [&](const Eigen::Vector3f& p) {
    return toCv(panelPixel(t, ViewKind::kTop, layout, p.cast<double>()));
  };
  const cv::Mat r0 = cv::imread((out / "round_0_top.png").string()), r1 = cv::imread((out / "round_1_top.png").string());
  const Rgb c0 = robotColour(0), c1 = robotColour(1);
  // Round 0 is decided on the initial captures (round -1) only.
  EXPECT_GT(countColour(r0, at(kR0Initial), 3, c0), 30);
  EXPECT_EQ(countColour(r0, at(kR0Initial), 3, c1), 0);
  EXPECT_GT(countColour(r0, at(kR1Initial), 3, c1), 30);
  EXPECT_EQ(countColour(r0, at(kR0Round0), 3, c0), 0) << "round 0's own captures come after its decision";
  // Round 1 also sees the captures taken in round 0.
  EXPECT_GT(countColour(r1, at(kR0Round0), 3, c0), 30);
  EXPECT_GT(countColour(r1, at(kR1Round0), 3, c1), 30);

  // Round 0's chosen views: bold arrows in the robot's colour at the candidate position (robot 0
  // chose k = 7 at angle -45 deg, robot 1 k = 1 at +45 deg); other candidates in gain colours.
  const auto ring = [](int k) {
    return Eigen::Vector3f(2.5f * std::cos(k * M_PI / 4), 2.5f * std::sin(k * M_PI / 4), 1.f);
  };
  EXPECT_GT(countColour(r0, at(ring(7)), 2, c0), 3);
  EXPECT_GT(countColour(r0, at(ring(1)), 2, c1), 3);
  EXPECT_GT(countColour(r0, at(ring(4)), 2, colours::kInfeasible), 3) << "k = 4 is unreachable: grey";
  // k = 5: best gain 51 (robot 1) of a round maximum of 71 (k = 7, robot 1) -> viridis(51/71).
  EXPECT_GT(countColour(r0, at(ring(5)), 2, viridis(51.0 / 71.0), 12), 2);
  // Round 1 has no chosen views in this trace: k = 7 (the round's best gain) is drawn in the top
  // colour of the gain map instead.
  EXPECT_GT(countColour(r1, at(ring(7)), 2, viridis(1.0), 12), 2);

  // Same in the iso view for robot 0's initial capture.
  const cv::Mat r0iso = cv::imread((out / "round_0_iso.png").string());
  EXPECT_GT(countColour(r0iso, toCv(panelPixel(t, ViewKind::kIso, layout, kR0Initial.cast<double>())), 3, c0), 10);

  // Paths image: robot 0's round-0 path passes (1.5, -2.2) in its colour.
  const cv::Mat paths = cv::imread((out / "paths_top.png").string());
  EXPECT_GT(countColour(paths, at(Eigen::Vector3f(1.5f, -2.2f, 1.f)), 2, c0), 3);
  EXPECT_GT(countColour(paths, at(Eigen::Vector3f(1.5f, 2.2f, 1.f)), 2, c1), 3);
  cleanUp(dir);
}

TEST(TraceRender, OptionalFilesMayBeMissing) {
  const fs::path dir = writeSyntheticTrace("minimal");
  for (const char* f : {"predictions.csv", "candidates.csv", "paths.csv", "ground_truth.ply"}) fs::remove(dir / f);
  const MissionTrace t = readMissionTrace(dir.string());
  EXPECT_FALSE(t.has_paths || t.has_candidates || t.has_predictions || t.has_ground_truth);
  TraceRenderOptions o;
  o.out_dir = (dir / "out").string();
  o.rounds = {1};
  o.views = {ViewKind::kSide};
  o.width = 160;
  o.height = 120;
  EXPECT_EQ(renderTraceImages(t, o).size(), 4u);  // round_1_side, final_side, strip_side, paths_top
  EXPECT_TRUE(fs::exists(dir / "out" / "paths_top.png"));
  cleanUp(dir);
}

#ifdef MAPNBV_RENDER_TRACE_BIN
TEST(TraceRender, CommandLinePrintsOneLinePerImage) {
  const fs::path dir = writeSyntheticTrace("cli");
  const std::string cmd = std::string(MAPNBV_RENDER_TRACE_BIN) + " " + dir.string() + " --out " +
                          (dir / "out").string() + " --rounds 0,last --views top --size 200x150 --title 'unit test'";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof(buf), p)) text += buf;
  EXPECT_EQ(::pclose(p), 0) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 5) << text;  // round 0, round 1, final, strip, paths
  EXPECT_NE(text.find("round_1_top.png"), std::string::npos) << text;
  const cv::Mat img = cv::imread((dir / "out" / "round_0_top.png").string());
  EXPECT_EQ(img.cols, 200);
  EXPECT_EQ(img.rows, 150);
  // Usage errors exit with 2, bad input with 1.
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(MAPNBV_RENDER_TRACE_BIN) + " " + dir.string() +
                                     " > /dev/null 2>&1").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(MAPNBV_RENDER_TRACE_BIN) + " " + dir.string() +
                                     " --out /tmp/x --rounds 9 > /dev/null 2>&1").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(MAPNBV_RENDER_TRACE_BIN) + " " + (dir / "nope").string() +
                                     " --out /tmp/x > /dev/null 2>&1").c_str())), 1);
  cleanUp(dir);
}
#endif

// Saved clouds (no trace): two files render in the first two palette colours where projected.
TEST(RenderClouds, TwoSavedCloudsInTheirPaletteColoursWhereProjected) {
  const fs::path dir = fs::temp_directory_path() / ("mapnbv_render_clouds_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  PointCloud a, b;  // two dense slabs side by side along x
  for (int i = 0; i < 150; ++i)  // 2 cm apart: no gaps between 2-pixel points at this scale
    for (int j = 0; j < 150; ++j) {
      a.emplace_back(-3.0f + 0.02f * i, -1.5f + 0.02f * j, 0.0f);
      b.emplace_back(0.5f + 0.02f * i, -1.5f + 0.02f * j, 0.0f);
    }
  writePly((dir / "a.ply").string(), a);
  writePly((dir / "b.ply").string(), b);
  const std::string cmd = std::string(MAPNBV_RENDER_CLOUDS_BIN) + " " + (dir / "a.ply").string() + " " +
                          (dir / "b.ply").string() + " --out " + (dir / "out").string() + " --views top --size 400x300";
  ASSERT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << cmd;
  const cv::Mat img = cv::imread((dir / "out" / "clouds_top.png").string());
  ASSERT_EQ(img.cols, 400);
  ASSERT_EQ(img.rows, 300);
  Eigen::AlignedBox3d box;
  for (const auto* c : {&a, &b})
    for (const auto& p : *c) box.extend(p.cast<double>());
  const RenderCamera cam = fitCamera(ViewKind::kTop, box, 400, 300);
  auto colourAt = [&](const Eigen::Vector3d& w) {
    const Eigen::Vector2d px = cam.project(w);
    const cv::Vec3b bgr = img.at<cv::Vec3b>(static_cast<int>(px.y()), static_cast<int>(px.x()));
    return Eigen::Vector3f(bgr[2] / 255.f, bgr[1] / 255.f, bgr[0] / 255.f);
  };
  const Rgb c0 = robotColour(0), c1 = robotColour(1);
  EXPECT_NEAR((colourAt({-1.5, 0.0, 0.0}) - Eigen::Vector3f(c0.r, c0.g, c0.b)).norm(), 0.0f, 0.05f);
  EXPECT_NEAR((colourAt({2.0, 0.0, 0.0}) - Eigen::Vector3f(c1.r, c1.g, c1.b)).norm(), 0.0f, 0.05f);
  // A missing file is an error naming it, exit status 1.
  const std::string bad = std::string(MAPNBV_RENDER_CLOUDS_BIN) + " " + (dir / "nope.ply").string() + " --out " +
                          (dir / "out2").string() + " 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(bad.c_str())), 1);
  fs::remove_all(dir);
}

// A team's legend fits its image: at 6 robots with flown distances the long form ("robot i
// (130.0 m)") is wider than 800 px, and the last robot's swatch used to fall off the edge.
TEST(RobotLegend, EveryRobotFitsTheImage) {
  for (int team : {2, 6, 16}) {
    SCOPED_TRACE(team);
    cv::Mat img(40, 800, CV_8UC3, cv::Scalar(255, 255, 255));
    const std::vector<std::string> suffix(team, "(130.0 m)");
    const int end = drawRobotLegendRow(img, team, cv::Point(6, 4), 0.55, suffix);
    EXPECT_LE(end, img.cols);
    for (int robot = 0; robot < team; ++robot) {
      const cv::Scalar c = robotColour(robot).bgrScalar();
      const cv::Vec3b want(static_cast<uchar>(c[0]), static_cast<uchar>(c[1]), static_cast<uchar>(c[2]));
      bool found = false;
      for (int y = 0; y < img.rows && !found; ++y)
        for (int x = 0; x < img.cols && !found; ++x) found = img.at<cv::Vec3b>(y, x) == want;
      EXPECT_TRUE(found) << "robot " << robot << "'s swatch is not in the image";
    }
  }
  cv::Mat wide(40, 800, CV_8UC3, cv::Scalar(255, 255, 255));
  EXPECT_LT(drawRobotLegendRow(wide, 2, cv::Point(6, 4), 0.55, {"(1.0 m)", "(2.0 m)"}), 400)
      << "a row that fits keeps its size";
}
