#pragma once
// Which points of a (predicted) cloud a candidate view would see: the paper applies hidden point
// removal (Katz, Tal, Basri 2007) before counting new points. Two selectable methods:
//  - "hpr": spherical flip of the points about the camera centre + convex hull (qhull); the
//    points whose flipped images are hull vertices are visible. Exact for dense samplings of
//    closed surfaces, O(n log n).
//  - "zbuffer": project into a depth buffer at (a scaled) camera resolution; a point is visible
//    if it is within a tolerance of the nearest depth in its pixel. Faster, resolution-limited.
// Both first restrict to the camera's field of view and range.
#include <memory>
#include <string>
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"
#include "mapnbv/sensing/camera_model.h"

namespace mapnbv {

struct VisibilityConfig {
  std::string type = "hpr";       // hpr | zbuffer
  // Flip radius R = max|p| * 10^exponent (Katz et al.'s gamma). Measured on a sampled sphere:
  // exact visible fractions for exponents 1-1.5 at 1.2-10 radii; from 2 up the convex hull
  // degrades numerically at close range (at 1.2 radii, 2.0 marks 55% visible instead of 8%).
  double hpr_radius_exponent = 1.5;
  double zbuffer_scale = 0.25;    // depth buffer resolution relative to the camera's
  double zbuffer_tolerance = 0.0; // metres; 0 = 2 * point spacing (voxel size)
  double point_spacing = 0.1;     // metres, voxel size of the clouds (for the tolerance)

  static VisibilityConfig fromConfig(ConfigReader& reader);
};

class VisibilityEstimator {
 public:
  using Config = VisibilityConfig;
  virtual ~VisibilityEstimator() = default;
  // Indices of `points` visible from a camera at T_world_camera (optical frame).
  virtual std::vector<int> visible(const PointCloud& points, const CameraModel& camera,
                                   const Transform& T_world_camera) const = 0;
  // The implementation registered under config.type (see common/registry.h).
  static std::unique_ptr<VisibilityEstimator> create(const VisibilityConfig& config);
};

// Indices inside the camera's field of view and range (both methods start from these).
std::vector<int> pointsInView(const PointCloud& points, const CameraModel& camera, const Transform& T_world_camera);

// Katz et al. 2007 hidden point removal for a viewpoint; `indices` restricts the input.
std::vector<int> hiddenPointRemoval(const PointCloud& points, const std::vector<int>& indices,
                                    const Eigen::Vector3d& viewpoint, double radius_exponent);

}  // namespace mapnbv
