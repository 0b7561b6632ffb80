#include <gtest/gtest.h>

#include <cmath>

#include <yaml-cpp/yaml.h>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/sim/mesh_io.h"
#include "mapnbv/sim/simulator.h"
#include "mapnbv/sim/surface_sampling.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
// A 2 x 2 x 2 m box target sitting on z = 0 at the origin.
SimulatorConfig boxConfig(const std::string& name) {
  const std::string dir = test::tempDir(name);
  writeObj(dir + "/box.obj", test::box({-1, -1, 0}, {1, 1, 2}));
  SimulatorConfig c;
  c.scene.target.mesh = dir + "/box.obj";
  c.scene.target.placement.anchor = "origin";
  c.scene.ground_truth.samples = 2000;
  c.camera.width = 64;
  c.camera.height = 48;
  c.initial_poses = {{Eigen::Vector3d(-5, 0, 1), 0.0}, {Eigen::Vector3d(5, 0, 1), M_PI}};
  return c;
}

// A random start around `mesh` (placed as written) for the start-rule tests: `robots` robots
// `spacing` m apart, a 32 x 24 camera (90 x 74 degrees), `samples` ground-truth samples.
SimulatorConfig randomStartConfig(const std::string& mesh, int robots, double spacing, int samples) {
  SimulatorConfig c;
  c.scene.target.mesh = mesh;
  c.scene.target.placement.anchor = "origin";
  c.scene.ground_truth.samples = samples;
  c.camera.width = 32;
  c.camera.height = 24;
  c.num_robots = robots;
  c.start_spacing = spacing;
  return c;
}

int countLabel(const Capture& c, Label l) {
  int n = 0;
  for (auto v : c.labels.data) n += v == static_cast<std::uint8_t>(l);
  return n;
}
}  // namespace

TEST(Simulator, TeleportJumpsAndArrivesNextStep) {
  SimulatorConfig cfg = boxConfig("sim_teleport");
  Simulator sim(cfg);
  sim.goToView(0, {Eigen::Vector3d(0, -6, 1), M_PI / 2});
  EXPECT_TRUE(sim.robot(0).moving);
  const auto arrived = sim.step();
  ASSERT_EQ(arrived, std::vector<int>{0});
  EXPECT_TRUE(sim.robot(0).pose.translation().isApprox(Eigen::Vector3d(0, -6, 1)));
  EXPECT_DOUBLE_EQ(sim.robot(0).distance_flown, 0.0);  // teleport does not fly
  const Capture c = sim.capture(0);
  EXPECT_GT(countLabel(c, Label::kTarget), 0);
  EXPECT_NEAR(c.depth.at(32, 24), 5.0f, 1e-3);  // facing the y = -1 face from y = -6
}

TEST(Simulator, FlyFollowsPathAtSpeedAndAccumulatesDistance) {
  SimulatorConfig cfg = boxConfig("sim_fly");
  cfg.motion_mode = "fly";
  cfg.speed = 2.0;
  cfg.time_step = 0.1;
  Simulator sim(cfg);
  // L-shaped path from (-5, 0, 1): 5 m along -y, then 5 m along +x: 10 m.
  sim.followPath(0, {{Eigen::Vector3d(-5, -5, 1), 0.0}, {Eigen::Vector3d(0, -5, 1), M_PI / 2}});
  int steps = 0;
  std::vector<int> arrived;
  while (arrived.empty() && steps < 1000) {
    arrived = sim.step();
    ++steps;
  }
  ASSERT_EQ(arrived, std::vector<int>{0});
  EXPECT_NEAR(sim.robot(0).distance_flown, 10.0, 1e-6);
  EXPECT_NEAR(sim.time(), 10.0 / 2.0, 0.1 + 1e-9);  // 10 m at 2 m/s on simulated time
  EXPECT_NEAR(yawOf(sim.robot(0).pose), M_PI / 2, 1e-9);
  EXPECT_EQ(sim.robot(0).collisions, 0u);
  EXPECT_FALSE(sim.robot(1).moving);
}

TEST(Simulator, FlightThroughTheObjectCountsACollision) {
  SimulatorConfig cfg = boxConfig("sim_collide");
  cfg.motion_mode = "fly";
  cfg.speed = 100.0;
  Simulator sim(cfg);
  sim.goToView(0, {Eigen::Vector3d(5, 0.5, 1), 0.0});  // straight through the box
  while (sim.step().empty()) {
  }
  EXPECT_GE(sim.robot(0).collisions, 1u);
}

TEST(Simulator, RobotInsideTheMeshGetsAnEmptyCapture) {
  SimulatorConfig cfg = boxConfig("sim_inside");
  cfg.initial_poses = {{Eigen::Vector3d(0, 0, 1), 0.0}};
  Simulator sim(cfg);
  const Capture c = sim.capture(0);
  EXPECT_TRUE(c.inside_geometry);
  for (float z : c.depth.data) ASSERT_TRUE(std::isnan(z));
  // Just outside: a normal capture.
  sim.goToView(0, {Eigen::Vector3d(-1.5, 0, 1), 0.0});
  sim.step();
  EXPECT_FALSE(sim.capture(0).inside_geometry);
}

TEST(Simulator, SameSeedSameMissionDifferentSeedDifferentStart) {
  SimulatorConfig cfg = boxConfig("sim_seed");
  cfg.initial_poses.clear();
  cfg.num_robots = 3;
  cfg.camera.noise_stddev = 0.01;
  Simulator a(cfg), b(cfg);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(a.robot(i).pose.isApprox(b.robot(i).pose));
  const Capture ca = a.capture(1), cb = b.capture(1);
  ASSERT_EQ(ca.depth.data.size(), cb.depth.data.size());
  for (std::size_t i = 0; i < ca.depth.data.size(); ++i)
    if (std::isfinite(ca.depth.data[i])) ASSERT_EQ(ca.depth.data[i], cb.depth.data[i]);
  EXPECT_EQ(a.scene().groundTruth().size(), b.scene().groundTruth().size());
  EXPECT_TRUE(a.scene().groundTruth()[17].isApprox(b.scene().groundTruth()[17]));
  cfg.seed = 2;
  Simulator c(cfg);
  EXPECT_FALSE(c.robot(0).pose.translation().isApprox(a.robot(0).pose.translation()));
  // Random start: robots close together, facing the object, outside it.
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d p = a.robot(i).pose.translation();
    EXPECT_GT(p.head<2>().norm(), 1.5);
    EXPECT_NEAR(wrapAngle(yawOf(a.robot(i).pose) - yawFacing(p, Eigen::Vector3d(0, 0, 1))), 0.0, 1e-9);
  }
}

TEST(GroundTruth, SamplesAreOnTheSurfaceAndAreaWeighted) {
  // Box 4 x 1 x 1: the four long faces hold 16 of 18 m^2.
  const TriangleMesh m = test::box({0, 0, 0}, {4, 1, 1});
  const PointCloud s = sampleSurface(m, 18000, 5);
  ASSERT_EQ(s.size(), 18000u);
  int on_end_faces = 0;
  for (const auto& p : s) {
    const bool on_x = std::abs(p.x()) < 1e-4 || std::abs(p.x() - 4) < 1e-4;
    const bool on_y = std::abs(p.y()) < 1e-4 || std::abs(p.y() - 1) < 1e-4;
    const bool on_z = std::abs(p.z()) < 1e-4 || std::abs(p.z() - 1) < 1e-4;
    ASSERT_TRUE(on_x || on_y || on_z);
    on_end_faces += on_x;
  }
  EXPECT_NEAR(on_end_faces / 18000.0, 2.0 / 18.0, 0.01);
}

TEST(GroundTruth, ExteriorFilterDropsBuriedSurfaces) {
  TriangleMesh outer = test::box({-2, -2, -2}, {2, 2, 2});
  outer.append(test::box({-1, -1, -1}, {1, 1, 1}));  // a part buried inside another
  RayCaster rc;
  rc.addMesh(outer, Label::kTarget);
  rc.commit();
  const PointCloud s = sampleSurface(outer, 4000, 1);
  const PointCloud kept = keepExteriorSamples(s, rc, 32, 100.f);
  for (const auto& p : kept) ASSERT_GT(p.cwiseAbs().maxCoeff(), 1.5f);  // only the outer box
  EXPECT_NEAR(static_cast<double>(kept.size()) / s.size(), 96.0 / 120.0, 0.03);  // 96 of 120 m^2 outside
}

// Pitched views: the camera gimbal takes the last waypoint's pitch, in both motion modes, and a
// camera above the box looking down sees its top, which a level camera at that height cannot.
TEST(Simulator, GimbalPitchFromTheLastWaypointLooksDownAtTheRoof) {
  for (const char* mode : {"teleport", "fly"}) {
    SimulatorConfig cfg = boxConfig(std::string("sim_gimbal_") + mode);
    cfg.motion_mode = mode;
    Simulator sim(cfg);
    const Eigen::Vector3d above(-3, 0, 8);  // 6 m above the box's top, beside it
    sim.followPath(0, {Waypoint{above, 0.0, 0.0}});
    for (int i = 0; i < 2000 && sim.robot(0).moving; ++i) sim.step();
    const Capture level = sim.capture(0);
    sim.followPath(0, {Waypoint{above, 0.0, 0.9}});  // same place, gimbal 0.9 rad down
    for (int i = 0; i < 2000 && sim.robot(0).moving; ++i) sim.step();
    const Capture pitched = sim.capture(0);
    EXPECT_NEAR(sim.robot(0).gimbal_pitch, 0.9, 1e-12) << mode;
    const Eigen::Vector3d axis = pitched.T_world_camera.linear().col(2);  // optical z
    EXPECT_NEAR(std::asin(-axis.z()), 0.9, 1e-9) << mode;
    EXPECT_EQ(countLabel(level, Label::kTarget), 0) << mode;  // looks over the box
    EXPECT_GT(countLabel(pitched, Label::kTarget), 50) << mode;
    EXPECT_THROW(sim.followPath(0, {Waypoint{above, 0.0, 2.0}}), std::invalid_argument);
  }
}

// A long object: start_standoff puts the team that far outside its box whatever the azimuth
// (start_distance_factor scales with the diagonal, beyond a camera's range around a 300 m hull).
TEST(Simulator, StartStandoffIsMeasuredFromTheBox) {
  const std::string dir = test::tempDir("sim_standoff");
  writeObj(dir + "/hull.obj", test::box({-30, -3, 0}, {30, 3, 4}));
  SimulatorConfig cfg = randomStartConfig(dir + "/hull.obj", 1, 0.0, 500);
  cfg.start_standoff = 8.0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    cfg.seed = seed;
    const Eigen::Vector3d p = Simulator(cfg).robot(0).pose.translation();
    const double dx = std::max(0.0, std::abs(p.x()) - 30.0), dy = std::max(0.0, std::abs(p.y()) - 3.0);
    EXPECT_NEAR(std::hypot(dx, dy), 8.0, 1e-6) << seed;  // (the start spacing is 0)
  }
}

// A cross-shaped object: its box's corners are empty. From the box, a start on a diagonal is
// far from any surface (a short-range camera would see nothing); from the surface, every start
// is start_standoff (horizontally) from the nearest point of it.
TEST(Simulator, StartStandoffFromTheSurface) {
  const std::string dir = test::tempDir("sim_standoff_surface");
  TriangleMesh cross = test::box({-15, -1, 0}, {15, 1, 3});
  cross.append(test::box({-1, -15, 0}, {1, 15, 3}));
  writeObj(dir + "/cross.obj", cross);
  SimulatorConfig cfg = randomStartConfig(dir + "/cross.obj", 1, 0.0, 4000);
  cfg.start_standoff = 5.0;
  const auto gap = [](const Simulator& sim) {
    const Eigen::Vector3d p = sim.robot(0).pose.translation();
    double best = 1e9;
    for (const auto& q : sim.scene().groundTruth()) best = std::min(best, (q.head<2>().cast<double>() - p.head<2>()).norm());
    return best;
  };
  double worst_box = 0.0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    cfg.seed = seed;
    cfg.start_standoff_from = "box";
    worst_box = std::max(worst_box, gap(Simulator(cfg)));
    cfg.start_standoff_from = "surface";
    const Simulator sim(cfg);
    EXPECT_NEAR(gap(sim), 5.0, 0.01) << seed;
    EXPECT_NEAR(sim.robot(0).pose.translation().z(), 1.5, 1e-9) << seed;  // half the height, as before
  }
  EXPECT_GT(worst_box, 8.0);  // some diagonal start from the box is far from the arms
  ConfigReader bad(YAML::Load("scene: {target: {mesh: " + dir + "/cross.obj}}\nrobots: {start_standoff_from: hull}"),
                   "sim.yaml");
  EXPECT_THROW(SimulatorConfig::fromConfig(bad), InputError);
}

// A ship: a low, long hull and a tall thin mast. From half the box's height (20 m) a level camera
// 8 m from the hull would see only the mast; from the surface the start comes down to the hull.
TEST(Simulator, StartFromTheSurfaceSeesTheNearestPart) {
  const std::string dir = test::tempDir("sim_standoff_ship");
  TriangleMesh ship = test::box({-30, -5, 0}, {30, 5, 4});
  ship.append(test::box({-0.3f, -0.3f, 4}, {0.3f, 0.3f, 40}));
  writeObj(dir + "/ship.obj", ship);
  SimulatorConfig cfg = randomStartConfig(dir + "/ship.obj", 1, 0.0, 4000);
  cfg.start_standoff = 8.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    cfg.seed = seed;
    cfg.start_standoff_from = "box";
    EXPECT_NEAR(Simulator(cfg).robot(0).pose.translation().z(), 20.0, 1e-9) << seed;
    cfg.start_standoff_from = "surface";
    Simulator sim(cfg);
    EXPECT_LE(sim.robot(0).pose.translation().z(), 4.0 + 0.8 * 8.0 * 0.75 + 1e-6) << seed;
    const Capture c = sim.capture(0);
    int hull = 0;
    for (std::size_t k = 0; k < c.depth.data.size(); ++k)
      hull += c.labels.data[k] == static_cast<std::uint8_t>(Label::kTarget) && std::isfinite(c.depth.data[k]);
    EXPECT_GT(hull, 40) << seed;  // of 768 pixels: the hull fills the lower part of the image
  }
}

// A random start inside an obstacle (a tree on the start ring) would trap or blind the team: it
// turns to the nearest azimuth (5 degree steps) where every robot is start_clearance from every
// obstacle; with no azimuth clear, an InputError naming robots.
TEST(Simulator, RandomStartKeepsClearOfObstacles) {
  const std::string dir = test::tempDir("sim_start_clear");
  writeObj(dir + "/box.obj", test::box({-1, -1, 0}, {1, 1, 2}));
  SimulatorConfig cfg = randomStartConfig(dir + "/box.obj", 3, 1.0, 500);
  cfg.seed = 7;
  const Simulator free_sim(cfg);
  const Eigen::Vector3d drawn = free_sim.robot(1).pose.translation();  // the middle robot
  // A 2 m tree (box) centred on the middle robot's drawn start.
  writeObj(dir + "/tree.obj", test::box((drawn - Eigen::Vector3d(1, 1, 1)).cast<float>(),
                                        (drawn + Eigen::Vector3d(1, 1, 1)).cast<float>()));
  SceneObjectConfig tree;
  tree.mesh = dir + "/tree.obj";
  tree.placement.anchor = "origin";
  cfg.scene.obstacles.push_back(tree);
  cfg.start_clearance = 0.0;  // no check: the robot starts in the tree
  {
    const Simulator sim(cfg);
    EXPECT_TRUE(sim.scene().insideGeometry(sim.robot(1).pose.translation()));
  }
  cfg.start_clearance = 1.0;
  const Simulator sim(cfg);
  const Eigen::AlignedBox3d box((drawn - Eigen::Vector3d(1, 1, 1)), (drawn + Eigen::Vector3d(1, 1, 1)));
  const double azimuth0 = std::atan2(drawn.y(), drawn.x());
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d p = sim.robot(i).pose.translation();
    EXPECT_FALSE(sim.scene().insideGeometry(p)) << i;
    EXPECT_GE(box.exteriorDistance(p), 1.0 - 1e-6) << i;
    // Same ring, same height; the azimuth moved, but no farther than it had to (< 90 degrees).
    EXPECT_NEAR(std::hypot(p.x(), p.y()), std::hypot(free_sim.robot(i).pose.translation().x(),
                                                     free_sim.robot(i).pose.translation().y()), 1e-6);
    EXPECT_NEAR(p.z(), drawn.z(), 1e-9);
  }
  const Eigen::Vector3d mid = sim.robot(1).pose.translation();
  const double turn = std::abs(std::remainder(std::atan2(mid.y(), mid.x()) - azimuth0, 2 * M_PI));
  EXPECT_GT(turn, 0.04);
  EXPECT_LT(turn, M_PI / 2);
  // A plate over the whole scene and a clearance that reaches it from every azimuth.
  writeObj(dir + "/roof.obj", test::box({-100, -100, 20}, {100, 100, 21}));
  cfg.scene.obstacles[0].mesh = dir + "/roof.obj";
  cfg.start_clearance = 50.0;
  try {
    Simulator blocked(cfg);
    ADD_FAILURE() << "a start within 50 m of the roof was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robots"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("start_clearance"), std::string::npos) << e.what();
  }
}

// Surroundings are sized and placed by the target: two walls along its long side at the gap,
// trees on the ring outside it; all are obstacles (the camera sees them as such, they block
// flights), and the trees' azimuths follow the seed.
TEST(Scene, SurroundingsFollowTheTarget) {
  const std::string dir = test::tempDir("scene_surroundings");
  writeObj(dir + "/hull.obj", test::box({-10, -2, 0}, {10, 2, 3}));  // 20 m long along x
  SceneConfig c;
  c.target.mesh = dir + "/hull.obj";
  c.target.placement.anchor = "origin";
  c.ground_truth.samples = 200;
  c.ground_plane.enabled = true;
  c.surroundings.walls = 2;
  c.surroundings.trees = 5;
  const Scene scene(c, 1);
  ASSERT_EQ(scene.obstacles().size(), 7u);
  for (int k = 0; k < 2; ++k) {  // walls: along x, 1.4 x 20 m long, 0.35 x 20 m beside the box, 8 m high
    const Eigen::AlignedBox3f w = scene.obstacles()[k].bounds();
    EXPECT_NEAR(w.sizes().x(), 28.f, 1e-4);
    EXPECT_NEAR(std::min(std::abs(w.min().y()), std::abs(w.max().y())), 2.f + 7.f, 1e-4);
    EXPECT_NEAR(w.max().z(), 8.f, 1e-4);
    EXPECT_NEAR(w.min().z(), 0.f, 1e-4);
  }
  EXPECT_GT(scene.obstacles()[0].bounds().min().y(), 0.f);  // one on each side
  EXPECT_LT(scene.obstacles()[1].bounds().max().y(), 0.f);
  for (int k = 2; k < 7; ++k) {  // trees 18 m from the centre, clear of the target
    const Eigen::Vector3f t = scene.obstacles()[k].bounds().center();
    EXPECT_NEAR(std::hypot(t.x(), t.y()), 18.f, 1e-3);
    EXPECT_FALSE(scene.obstacles()[k].bounds().intersects(scene.targetBounds()));
  }
  // A flight through a wall is blocked; the camera inside a tree is inside geometry.
  EXPECT_TRUE(scene.segmentBlocked(Eigen::Vector3d(0, 5, 2), Eigen::Vector3d(0, 15, 2)));
  EXPECT_TRUE(scene.insideGeometry(scene.obstacles()[2].bounds().center().cast<double>()));
  // Another seed: other azimuths.
  const Scene other(c, 2);
  EXPECT_FALSE(other.obstacles()[2].bounds().center().isApprox(scene.obstacles()[2].bounds().center(), 1e-3f));
}

TEST(Scene, SurroundingsKeysAreChecked) {
  const std::string dir = test::tempDir("scene_surroundings_keys");
  writeObj(dir + "/box.obj", test::box({-1, -1, 0}, {1, 1, 2}));
  auto parse = [&](const std::string& surroundings) {
    ConfigReader r(YAML::Load("target: {mesh: " + dir + "/box.obj}\nsurroundings: " + surroundings), "scene");
    return SceneConfig::fromConfig(r);
  };
  EXPECT_EQ(parse("{walls: 1, trees: 3}").surroundings.trees, 3);
  EXPECT_THROW(parse("{walls: 3}"), InputError);
  EXPECT_THROW(parse("{trees: 2, tree_ring_of_size: 0.4}"), InputError);  // inside the target
  EXPECT_THROW(parse("{wall_gap: 1}"), InputError);                        // unknown key
}
