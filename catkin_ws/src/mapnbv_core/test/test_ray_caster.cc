#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mapnbv/common/errors.h"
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

TEST(DepthSegmentation, InvalidPixelsAreDroppedAndLabelsSelectTheTarget) {
  const CameraModel cam = CameraModel::fromHorizontalFov(4, 1, M_PI / 2, 0.1, 10.0);
  DepthImage depth(4, 1);
  LabelImage labels(4, 1, static_cast<std::uint8_t>(Label::kTarget));
  depth.data = {std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::infinity(), 50.f, 2.f};
  labels.at(2, 0) = static_cast<std::uint8_t>(Label::kTarget);
  SegmentationConfig cfg;
  cfg.scene_stride = 1;
  cfg.free_stride = 1;
  const SegmentedFrame f = segmentDepth(cam, depth, &labels, cameraLookingAlongX({0, 0, 0}), cfg);
  ASSERT_EQ(f.object_points.size(), 1u);       // only the 2 m pixel
  EXPECT_NEAR(f.object_points[0].x(), 2.0f, 1e-5);
  EXPECT_EQ(f.dropped_invalid, 3);             // NaN, too close, beyond max range
  EXPECT_EQ(f.free_rays_end.size(), 1u);       // the 50 m pixel clears space up to 10 m
  EXPECT_NEAR(f.free_rays_end[0].x(), 10.0f, 1e-4);
  labels.at(3, 0) = static_cast<std::uint8_t>(Label::kObstacle);
  const SegmentedFrame g = segmentDepth(cam, depth, &labels, cameraLookingAlongX({0, 0, 0}), cfg);
  EXPECT_TRUE(g.object_points.empty());        // obstacles are not the object...
  EXPECT_EQ(g.scene_points.size(), 1u);        // ...but they are in the scene cloud (OctoMap)
}

TEST(DepthSegmentation, WithoutLabelsABoxFilterSelectsTheObject) {
  RayCaster rc;
  rc.addMesh(test::box({4, -1, 0}, {5, 1, 2}), Label::kTarget);      // object
  rc.addMesh(test::box({-50, -50, -1}, {50, 50, 0}), Label::kGround);  // ground slab
  rc.commit();
  const CameraModel cam = CameraModel::fromHorizontalFov(64, 48, M_PI / 2, 0.1, 30);
  DepthImage depth;
  rc.render(cam, cameraLookingAlongX({0, 0, 1}), &depth, nullptr);
  SegmentationConfig cfg;
  cfg.use_labels = false;               // a real camera without a mask
  cfg.box_min = Eigen::Vector3d(-100, -100, 0.05);  // drop the ground
  cfg.box_max = Eigen::Vector3d(100, 100, 100);
  const SegmentedFrame f = segmentDepth(cam, depth, nullptr, cameraLookingAlongX({0, 0, 1}), cfg);
  ASSERT_FALSE(f.object_points.empty());
  for (const auto& p : f.object_points) ASSERT_GT(p.z(), 0.05f);
  int on_face = 0;
  for (const auto& p : f.object_points) on_face += std::abs(p.x() - 4.f) < 1e-3f;
  EXPECT_EQ(on_face, static_cast<int>(f.object_points.size()));
  EXPECT_THROW(segmentDepth(CameraModel::fromHorizontalFov(32, 48, M_PI / 2), depth, nullptr,
                            cameraLookingAlongX({0, 0, 1}), cfg),
               InputError);  // image size disagrees with camera_info
}
