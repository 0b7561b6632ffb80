#include <gtest/gtest.h>

#include <cmath>

#include "mapnbv/common/transforms.h"
#include "mapnbv/sensing/camera_model.h"

using namespace mapnbv;

TEST(CameraModel, FocalLengthFromHorizontalFov) {
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2);
  EXPECT_NEAR(cam.fx(), 320.0, 1e-9);  // tan(45 deg) = 1
  EXPECT_NEAR(cam.horizontalFov(), M_PI / 2, 1e-9);
  EXPECT_NEAR(cam.verticalFov(), 2 * std::atan(240.0 / 320.0), 1e-9);
}

TEST(CameraModel, ReprojectionRoundTrip) {
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, 1.2);
  for (double u : {0.5, 100.25, 320.0, 639.5})
    for (double v : {0.5, 240.0, 479.5})
      for (double z : {0.3, 2.0, 55.0}) {
        const Eigen::Vector3f p = cam.backProject(u, v, z);
        double u2, v2;
        ASSERT_TRUE(cam.project(p, &u2, &v2));
        EXPECT_NEAR(u2, u, 1e-3 * z);
        EXPECT_NEAR(v2, v, 1e-3 * z);
        EXPECT_NEAR(p.z(), z, 1e-5 * z);
      }
}

TEST(CameraModel, PointsBehindOrOutsideAreNotInView) {
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.1, 10.0);
  EXPECT_TRUE(cam.inView(Eigen::Vector3f(0, 0, 5)));
  EXPECT_FALSE(cam.inView(Eigen::Vector3f(0, 0, -5)));
  EXPECT_FALSE(cam.inView(Eigen::Vector3f(6, 0, 5)));   // 50 deg off axis > 45
  EXPECT_FALSE(cam.inView(Eigen::Vector3f(0, 0, 20)));  // beyond max range
}

TEST(Transforms, OpticalFrameLooksAlongBodyX) {
  const Eigen::Matrix3d R = opticalToBodyRotation();
  EXPECT_TRUE((R * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));   // forward
  EXPECT_TRUE((R * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY()));  // right
  EXPECT_TRUE((R * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ()));  // down
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
}

TEST(Transforms, YawFacingAndPitch) {
  EXPECT_NEAR(yawFacing(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 0)), M_PI, 1e-12);
  const Transform t = poseFromXYZYaw(Eigen::Vector3d(1, 2, 3), 0.7, 0.3);
  const Eigen::Vector3d fwd = t.linear().col(0);
  EXPECT_LT(fwd.z(), 0.0);  // positive pitch looks down
  EXPECT_NEAR(yawOf(t), 0.7, 1e-9);
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-9);
  EXPECT_NEAR(wrapAngle(-0.5), -0.5, 1e-12);
}

// A view straight down (the cap's top view) keeps its heading through a pose message: its x
// axis is vertical, and taking yaw from it gave rounding noise (the simulator then turned the
// image about the view axis and saw other points than the batch runner).
TEST(Transforms, YawOfAViewStraightDown) {
  for (const double yaw : {0.0, 0.7, -2.1, 3.0}) {
    for (const double pitch : {M_PI / 2, -M_PI / 2, M_PI / 2 - 1e-7}) {
      Transform t = poseFromXYZYaw(Eigen::Vector3d(1, 2, 3), yaw, pitch);
      // As a geometry_msgs quaternion carries it: through a normalized quaternion.
      t.linear() = Eigen::Quaterniond(t.linear()).normalized().toRotationMatrix();
      EXPECT_NEAR(wrapAngle(yawOf(t) - yaw), 0.0, 1e-6) << "yaw " << yaw << ", pitch " << pitch;
    }
  }
}
