#include "mapnbv/common/transforms.h"

#include <cmath>

namespace mapnbv {

Eigen::Matrix3d opticalToBodyRotation() {
  // Columns: optical x (right) = -body y, optical y (down) = -body z, optical z (fwd) = body x.
  Eigen::Matrix3d r;
  r << 0, 0, 1,
      -1, 0, 0,
       0, -1, 0;
  return r;
}

Transform poseFromXYZYaw(const Eigen::Vector3d& position, double yaw, double pitch) {
  Transform t = Transform::Identity();
  t.translation() = position;
  // Pitch about body y; positive pitch tilts the nose (camera) down, as in REP-103 y-left.
  t.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return t;
}

double yawOf(const Transform& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  if (x.head<2>().norm() > 1e-6) return std::atan2(x.y(), x.x());
  // x is (nearly) vertical: a view straight down or up, whose heading the x axis has lost to
  // rounding. Yaw-then-pitch keeps the y axis level at (-sin yaw, cos yaw, 0).
  const Eigen::Vector3d y = pose.linear().col(1);
  return std::atan2(-y.x(), y.y());
}

double yawFacing(const Eigen::Vector3d& from, const Eigen::Vector3d& target) {
  const Eigen::Vector3d d = target - from;
  return std::atan2(d.y(), d.x());
}

double wrapAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0) a += 2.0 * M_PI;
  return a - M_PI;
}

}  // namespace mapnbv
