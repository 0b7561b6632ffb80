#pragma once
// Basic types shared by every area of the core.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>
#include <cstdint>
#include <vector>

namespace mapnbv {

using Point = Eigen::Vector3f;
// Plain vector of points; Vector3f has no alignment requirement, so std::allocator is fine.
using PointCloud = std::vector<Point>;
using Transform = Eigen::Isometry3d;

// Segmentation labels written by the simulator and read by depth segmentation.
enum class Label : std::uint8_t { kBackground = 0, kTarget = 1, kObstacle = 2, kGround = 3 };

}  // namespace mapnbv
