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

// The axis-aligned box round a cloud (empty for an empty cloud).
inline Eigen::AlignedBox3d boundingBox(const PointCloud& cloud) {
  Eigen::AlignedBox3d box;
  for (const Point& p : cloud) box.extend(p.cast<double>());
  return box;
}

// Segmentation labels written by the simulator and read by depth segmentation.
enum class Label : std::uint8_t { kBackground = 0, kTarget = 1, kObstacle = 2, kGround = 3 };

}  // namespace mapnbv
