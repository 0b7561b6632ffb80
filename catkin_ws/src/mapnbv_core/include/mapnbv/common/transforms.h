#pragma once
// Frame conventions (REP-103/105): world is ENU-like (z up); base_link x forward, y left, z up;
// camera_optical z forward, x right, y down.
#include "mapnbv/common/types.h"

namespace mapnbv {

// Rotation from camera_optical to base_link for a camera looking along base_link +x.
Eigen::Matrix3d opticalToBodyRotation();

// Body pose from position, yaw and (camera) pitch; pitch > 0 looks down.
Transform poseFromXYZYaw(const Eigen::Vector3d& position, double yaw, double pitch = 0.0);

// Yaw of the body x axis in the world xy plane (of the y axis, for a view straight down or up).
double yawOf(const Transform& pose);

// Yaw that makes a body at `from` face `target` (horizontally).
double yawFacing(const Eigen::Vector3d& from, const Eigen::Vector3d& target);

// Wrap an angle to (-pi, pi].
double wrapAngle(double a);

}  // namespace mapnbv
