#include <gtest/gtest.h>

#include <cmath>

#include "mapnbv/common/transforms.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/ray_caster.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
// Camera at the origin looking along world +x.
Transform cameraLookingAlongX(const Eigen::Vector3d& p) {
  Transform t = poseFromXYZYaw(p, 0.0);
  t.linear() = t.linear() * opticalToBodyRotation();
  return t;
}
}  // namespace

TEST(RayCaster, DepthOfABoxFaceIsAnalytic) {
  RayCaster rc;
  // Face at x = 5 spanning y, z in [-10, 10]: fills the whole 90 deg view.
  rc.addMesh(test::box({5, -10, -10}, {6, 10, 10}), Label::kTarget);
  rc.commit();
  const CameraModel cam = CameraModel::fromHorizontalFov(64, 48, M_PI / 2, 0.1, 100);
  DepthImage depth;
  LabelImage labels;
  rc.render(cam, cameraLookingAlongX({0, 0, 0}), &depth, &labels);
  for (int v = 0; v < 48; ++v)
    for (int u = 0; u < 64; ++u) {
      // Depth is z along the optical axis, so a plane facing the camera has constant depth.
      ASSERT_NEAR(depth.at(u, v), 5.0f, 1e-4) << u << "," << v;
      ASSERT_EQ(labels.at(u, v), static_cast<int>(Label::kTarget));
    }
}

TEST(RayCaster, NoReturnIsPlusInfAndTooCloseIsMinusInf) {
  RayCaster rc;
  rc.addMesh(test::box({0.05f, -0.01f, -0.01f}, {0.06f, 0.01f, 0.01f}), Label::kObstacle);  // tiny, too close
  rc.commit();
  const CameraModel cam = CameraModel::fromHorizontalFov(65, 49, M_PI / 2, 0.1, 100);
  DepthImage depth;
  LabelImage labels;
  rc.render(cam, cameraLookingAlongX({0, 0, 0}), &depth, &labels);
  EXPECT_TRUE(std::isinf(depth.at(32, 24)) && depth.at(32, 24) < 0);  // 0.05 m < min range
  EXPECT_TRUE(std::isinf(depth.at(0, 0)) && depth.at(0, 0) > 0);      // nothing there
  EXPECT_EQ(labels.at(0, 0), static_cast<int>(Label::kBackground));
}

TEST(RayCaster, OffAxisPixelDepthMatchesPlaneIntersection) {
  RayCaster rc;
  // Plane x = 4 tilted? Use a box face at x = 4 and check back-projection lands on it.
  rc.addMesh(test::box({4, -20, -20}, {5, 20, 20}), Label::kTarget);
  rc.commit();
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.1, 100);
  DepthImage depth;
  LabelImage labels;
  const Transform T = cameraLookingAlongX({0, 1, 2});
  rc.render(cam, T, &depth, &labels, 2);
  SegmentationConfig cfg;
  const SegmentedFrame f = segmentDepth(cam, depth, &labels, T, cfg);
  ASSERT_EQ(f.object_points.size(), 640u * 480u);
  for (std::size_t i = 0; i < f.object_points.size(); i += 997) EXPECT_NEAR(f.object_points[i].x(), 4.0f, 1e-3);
}

TEST(RayCaster, LabelsFollowGeometry) {
  RayCaster rc;
  rc.addMesh(test::box({5, -10, -10}, {6, 0, 10}), Label::kTarget);   // left half of the view (y > 0 is left)
  rc.addMesh(test::box({5, 0.01f, -10}, {6, 10, 10}), Label::kObstacle);
  rc.commit();
  const CameraModel cam = CameraModel::fromHorizontalFov(64, 48, M_PI / 2, 0.1, 100);
  DepthImage depth;
  LabelImage labels;
  rc.render(cam, cameraLookingAlongX({0, 0, 0}), &depth, &labels);
  // Image right (u large) = world -y = target; image left = +y = obstacle.
  EXPECT_EQ(labels.at(60, 24), static_cast<int>(Label::kTarget));
  EXPECT_EQ(labels.at(3, 24), static_cast<int>(Label::kObstacle));
}

TEST(RayCaster, CastRaysReportsDistanceAndOutwardNormal) {
  RayCaster rc;
  rc.addMesh(test::box({-1, -1, -1}, {1, 1, 1}), Label::kTarget);
  rc.commit();
  std::vector<RayHit> hits;
  rc.castRays({{-5, 0, 0}, {0, 0, 0}, {0, 5, 0}}, {{1, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 100.f, &hits);
  ASSERT_EQ(hits.size(), 3u);
  EXPECT_NEAR(hits[0].distance, 4.0f, 1e-5);
  EXPECT_LT(hits[0].normal.dot(Eigen::Vector3f::UnitX()), 0.f);  // outside: face points at us
  EXPECT_NEAR(hits[1].distance, 1.0f, 1e-5);
  EXPECT_GT(hits[1].normal.dot(Eigen::Vector3f::UnitX()), 0.f);  // inside: face points away
  EXPECT_TRUE(std::isinf(hits[2].distance));
}
