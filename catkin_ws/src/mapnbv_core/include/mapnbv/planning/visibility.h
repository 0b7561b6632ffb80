#pragma once
// Which points of a (predicted) cloud a candidate view would see: the paper applies hidden point
// removal (Katz, Tal, Basri 2007) before counting new points. Three selectable methods:
//  - "hpr": spherical flip of the points about the camera centre + convex hull (qhull); the
//    points whose flipped images are hull vertices are visible. Exact for dense samplings of
//    closed surfaces, O(n log n).
//  - "zbuffer": project into a depth buffer at (a scaled) camera resolution; a point is visible
//    if it is within a tolerance of the nearest depth in its pixel. Faster, resolution-limited.
//  - "surfels": every point is a small disc in its local surface plane (the plane of its nearest
//    neighbours), sized by its local spacing; a point is visible when the ray from the camera to
//    it meets no other disc first (Embree), short of its own radius. The discs close the surface
//    between samples, so rays do not slip through it, and lie along it, so the point's own
//    neighbours block grazing views far less than the z-buffer's camera-facing splats do.
//  - "voxel_surfels": the same with one disc per occupied voxel (through its points' centroid,
//    in the plane of its neighbourhood) and one ray per voxel that holds targets, answering for
//    all its points: about 3x fewer discs and rays, at the voxel's resolution, which is what the
//    information gain counts.
// All first restrict to the camera's field of view and range.
#include <memory>
#include <string>
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"
#include "mapnbv/sensing/camera_model.h"

namespace mapnbv {

struct VisibilityConfig {
  std::string type = "hpr";       // hpr | zbuffer | surfels | voxel_surfels
  // Flip radius R = max|p| * 10^exponent (Katz et al.'s gamma). Measured on a sampled sphere:
  // exact visible fractions for exponents 1-1.5 at 1.2-10 radii; from 2 up the convex hull
  // degrades numerically at close range (at 1.2 radii, 2.0 marks 55% visible instead of 8%).
  double hpr_radius_exponent = 1.5;
  double zbuffer_scale = 0.25;    // depth buffer resolution relative to the camera's
  double zbuffer_tolerance = 0.0; // metres; 0 = 2 * point spacing (voxel size)
  double point_spacing = 0.1;     // metres, voxel size of the clouds (for the tolerance)
  // surfels: a disc's radius is this x the distance to the point's surfel_neighbours-th nearest
  // neighbour, at most 2 x point_spacing; a point with fewer neighbours within 3 x point_spacing
  // is a disc of radius point_spacing facing the camera (a stray point still occludes).
  double surfel_radius_scale = 0.9;
  int surfel_neighbours = 6;
  // A disc within own_surface_distance of the target and own_surface_height of its plane (both
  // x point_spacing) is the target's own surface: it does not hide the target. Raises recall at
  // grazing angles, costs precision where thin parts lie close (0: off; 2 and 0.25 on the default
  // airplane: precision 0.96 -> 0.92, recall 0.69 -> 0.78).
  double surfel_own_surface_distance = 0.0;
  double surfel_own_surface_height = 0.25;
  // voxel_surfels: each voxel's disc radius, x point_spacing (the voxel); the own-surface keys
  // above apply too.
  double voxel_surfel_radius = 1.0;

  static VisibilityConfig fromConfig(ConfigReader& reader);
};

class VisibilityEstimator {
 public:
  using Config = VisibilityConfig;
  virtual ~VisibilityEstimator() = default;
  // Indices of `points` visible from a camera at T_world_camera (optical frame).
  virtual std::vector<int> visible(const PointCloud& points, const CameraModel& camera,
                                   const Transform& T_world_camera) const = 0;
  // For each camera pose, the indices of `targets` (sorted indices into `points`) visible from
  // it; every point of `points` occludes. One call for all candidate views of a cloud, so a
  // method can build its structure once. Default: visible() per pose, in parallel over the poses
  // (`threads` 0: the OpenMP default). Each result is sorted.
  virtual std::vector<std::vector<int>> visibleTargets(const PointCloud& points, const std::vector<int>& targets,
                                                       const CameraModel& camera,
                                                       const std::vector<Transform>& T_world_cameras,
                                                       int threads) const;
  // The implementation registered under config.type (see common/registry.h).
  static std::unique_ptr<VisibilityEstimator> create(const VisibilityConfig& config);
};

// Indices inside the camera's field of view and range (both methods start from these).
std::vector<int> pointsInView(const PointCloud& points, const CameraModel& camera, const Transform& T_world_camera);

// Katz et al. 2007 hidden point removal for a viewpoint; `indices` restricts the input.
std::vector<int> hiddenPointRemoval(const PointCloud& points, const std::vector<int>& indices,
                                    const Eigen::Vector3d& viewpoint, double radius_exponent);

}  // namespace mapnbv
