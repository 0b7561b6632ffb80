// Visibility of point clouds from candidate views (planning/visibility.h): hidden point removal,
// the z-buffer, surfels and voxel surfels, against analytic answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/registry.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/visibility.h"
#include "test_helpers.h"

using namespace mapnbv;
using test::fibonacciSphere;

namespace {
Transform cameraAt(const Eigen::Vector3d& p, const Eigen::Vector3d& target) {
  Transform t = poseFromXYZYaw(p, yawFacing(p, target));
  t.linear() = t.linear() * opticalToBodyRotation();
  return t;
}
// n points uniformly at random on the square |x|, |y| <= half at height z (random sampling has
// gaps and clumps, as a network's output does).
PointCloud randomSquare(int n, float half, float z, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-half, half);
  PointCloud pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), z);
  return pts;
}
VisibilityConfig surfels(double spacing) {
  VisibilityConfig c;
  c.type = "surfels";
  c.point_spacing = spacing;
  return c;
}
// The two disc methods on a cloud of about `spacing` between points: surfels at that spacing,
// voxel surfels with voxels sqrt(3) x larger (three points a voxel, as the planner's predicted
// clouds hold).
const std::vector<std::string> kDiscMethods = {"surfels", "voxel_surfels"};
VisibilityConfig discs(const std::string& type, double spacing) {
  VisibilityConfig c = surfels(type == "surfels" ? spacing : std::sqrt(3.0) * spacing);
  c.type = type;
  return c;
}
std::vector<int> allIndices(const PointCloud& pts) {
  std::vector<int> all(pts.size());
  std::iota(all.begin(), all.end(), 0);
  return all;
}
}  // namespace

TEST(Visibility, HprOnASphereSeesTheExpectedCap) {
  // From distance D the visible cap of a sphere of radius r has area fraction (1 - r/D) / 2.
  const PointCloud sphere = fibonacciSphere(4000, 1.0f);
  std::vector<int> all(sphere.size());
  std::iota(all.begin(), all.end(), 0);
  for (double D : {1.2, 1.5, 2.0, 4.0, 10.0}) {
    const auto vis = hiddenPointRemoval(sphere, all, Eigen::Vector3d(D, 0, 0), VisibilityConfig{}.hpr_radius_exponent);
    const double expected = 0.5 * (1.0 - 1.0 / D);
    EXPECT_NEAR(static_cast<double>(vis.size()) / sphere.size(), expected, 0.03) << "D = " << D;
    int beyond_horizon = 0;
    for (int i : vis) beyond_horizon += sphere[i].x() < 1.0 / D - 0.1;
    EXPECT_LT(beyond_horizon, 0.02 * sphere.size()) << "D = " << D;
  }
}

TEST(Visibility, HprAndZBufferAgreeOnAnOccludedSphere) {
  // Two spheres in a row: the far one is mostly hidden behind the near one.
  PointCloud pts = fibonacciSphere(3000, 1.0f, {3, 0, 0});
  const PointCloud far = fibonacciSphere(3000, 1.0f, {6, 0, 0});
  pts.insert(pts.end(), far.begin(), far.end());
  const CameraModel cam = CameraModel::fromHorizontalFov(320, 240, M_PI / 2, 0.1, 50);
  const Transform T = cameraAt({0, 0, 0}, {1, 0, 0});
  VisibilityConfig hc, zc;
  zc.type = "zbuffer";
  zc.zbuffer_scale = 0.5;
  zc.point_spacing = 0.08;
  const auto h = VisibilityEstimator::create(hc)->visible(pts, cam, T);
  const auto z = VisibilityEstimator::create(zc)->visible(pts, cam, T);
  auto far_count = [](const std::vector<int>& v) { return std::count_if(v.begin(), v.end(), [](int i) { return i >= 3000; }); };
  EXPECT_LT(far_count(h), 150);  // only a thin rim of the far sphere shows
  EXPECT_LT(far_count(z), 150);
  std::vector<int> inter;
  std::set_intersection(h.begin(), h.end(), z.begin(), z.end(), std::back_inserter(inter));
  const double agreement = 2.0 * inter.size() / (h.size() + z.size());
  EXPECT_GT(agreement, 0.8) << "hpr " << h.size() << " zbuffer " << z.size() << " both " << inter.size();
  VisibilityConfig bad;
  bad.type = "raytrace";
  EXPECT_THROW(VisibilityEstimator::create(bad), InputError);
}


TEST(Visibility, SurfelsOnASphereSeeTheExpectedCap) {
  // Unlike HPR's flip, the disc methods' answer is exact up to the discs' size: the points in
  // front of the horizon cos(angle) > r / D, none behind it.
  const PointCloud sphere = fibonacciSphere(6000, 1.0f);
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, 2.4, 0.05, 50);
  for (const std::string& type : kDiscMethods) {
    const auto est = VisibilityEstimator::create(discs(type, 0.05));
    for (double D : {1.5, 2.0, 4.0, 10.0}) {
      const auto vis = est->visible(sphere, cam, cameraAt({D, 0, 0}, {0, 0, 0}));
      const std::vector<int> in_view = pointsInView(sphere, cam, cameraAt({D, 0, 0}, {0, 0, 0}));
      int truth = 0, found = 0, wrong = 0;
      for (int i : in_view) truth += sphere[i].x() > 1.0 / D + 0.03;  // clearly in front of the horizon
      for (int i : vis) {
        found += sphere[i].x() > 1.0 / D + 0.03;
        wrong += sphere[i].x() < 1.0 / D - 0.1;  // clearly behind it
      }
      EXPECT_GE(found, 0.98 * truth) << type << " D = " << D;
      EXPECT_LE(wrong, 0.01 * vis.size()) << type << " D = " << D;
    }
  }
}

TEST(Visibility, SurfelsSeeAFlatSurfaceAtAGrazingAngle) {
  // A camera 1 m above a 10 m square of random samples, 4 m from its edge: the far points are
  // seen at 5-15 degrees. Nothing is in front of any of them, so all in view are visible; discs
  // facing the camera (the z-buffer's splats) hide each other at such angles.
  const PointCloud ground = randomSquare(20000, 5.f, 0.f, 1);  // ~0.07 m apart
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.1, 50);
  const Transform T = cameraAt({-9, 0, 1}, {0, 0, 0});
  const std::vector<int> in_view = pointsInView(ground, cam, T);
  ASSERT_GT(in_view.size(), 5000u);
  for (const std::string& type : kDiscMethods) {
    const auto vis = VisibilityEstimator::create(discs(type, 0.07))->visible(ground, cam, T);
    EXPECT_GE(vis.size(), 0.97 * in_view.size()) << type;
  }
}

TEST(Visibility, SurfelsCloseTheSurfaceBetweenRandomSamples) {
  // A wall of random samples between the camera and a cluster behind it: no ray slips through.
  PointCloud pts = randomSquare(8000, 3.f, 0.f, 2);  // the wall z = 0, ~0.07 m apart
  const int wall = static_cast<int>(pts.size());
  const PointCloud behind = randomSquare(500, 1.f, -1.f, 3);
  pts.insert(pts.end(), behind.begin(), behind.end());
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.1, 50);
  Transform T = Transform::Identity();  // optical axis (z) straight down from 4 m
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0, 0, 4);
  for (const std::string& type : kDiscMethods) {
    const auto vis = VisibilityEstimator::create(discs(type, 0.07))->visible(pts, cam, T);
    const auto hidden_seen = std::count_if(vis.begin(), vis.end(), [&](int i) { return i >= wall; });
    EXPECT_LE(hidden_seen, 5) << type << ": of " << behind.size() << " points behind the wall";
    EXPECT_GE(static_cast<int>(vis.size()) - hidden_seen,
              0.97 * pointsInView(PointCloud(pts.begin(), pts.begin() + wall), cam, T).size())
        << type;
  }
}

TEST(Visibility, TargetsAreTheVisiblePointsAmongThem) {
  // visibleTargets answers for a subset of the points, every point still occluding, and agrees
  // with visible() for each method.
  PointCloud pts = fibonacciSphere(3000, 1.0f, {3, 0, 0});
  const PointCloud far = fibonacciSphere(3000, 1.0f, {6, 0, 0});
  pts.insert(pts.end(), far.begin(), far.end());
  const CameraModel cam = CameraModel::fromHorizontalFov(320, 240, M_PI / 2, 0.1, 50);
  const std::vector<Transform> poses = {cameraAt({0, 0, 0}, {1, 0, 0}), cameraAt({4.5, 4, 0}, {4.5, 0, 0})};
  std::vector<int> targets;
  for (int i = 1; i < static_cast<int>(pts.size()); i += 3) targets.push_back(i);
  for (const std::string& type : Registry<VisibilityEstimator>::types()) {
    VisibilityConfig c = surfels(0.08);
    c.type = type;
    const auto est = VisibilityEstimator::create(c);
    const auto per_view = est->visibleTargets(pts, targets, cam, poses, 2);
    ASSERT_EQ(per_view.size(), poses.size());
    for (std::size_t v = 0; v < poses.size(); ++v) {
      const auto vis = est->visible(pts, cam, poses[v]);
      std::vector<int> expected;
      std::set_intersection(vis.begin(), vis.end(), targets.begin(), targets.end(), std::back_inserter(expected));
      EXPECT_EQ(per_view[v], expected) << type << " view " << v;
      EXPECT_FALSE(expected.empty()) << type << " view " << v;
    }
    EXPECT_TRUE(est->visibleTargets(pts, {}, cam, poses, 1)[0].empty());
    EXPECT_TRUE(est->visibleTargets({}, {}, cam, poses, 1)[1].empty());
  }
}

TEST(Visibility, SurfelKeysAreChecked) {
  YAML::Node n = YAML::Load("{type: surfels, surfel_radius_scale: 0.0}");
  ConfigReader r(n, "visibility");
  EXPECT_THROW(VisibilityConfig::fromConfig(r), InputError);
  YAML::Node m = YAML::Load("{type: surfels, surfel_neighbours: 2}");
  ConfigReader q(m, "visibility");
  EXPECT_THROW(VisibilityConfig::fromConfig(q), InputError);
  YAML::Node ok = YAML::Load("{type: surfels, surfel_radius_scale: 1.2, surfel_own_surface_distance: 0}");
  ConfigReader o(ok, "visibility");
  const VisibilityConfig c = VisibilityConfig::fromConfig(o);
  EXPECT_EQ(c.type, "surfels");
  EXPECT_DOUBLE_EQ(c.surfel_radius_scale, 1.2);
  for (const char* bad : {"{type: voxel_surfels, voxel_surfel_radius: 0.1}", "{type: voxel_surfels, voxel_surfel_radius: 9}"}) {
    ConfigReader b(YAML::Load(bad), "visibility");
    try {
      VisibilityConfig::fromConfig(b);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("voxel_surfel_radius"), std::string::npos) << e.what();
    }
  }
}
