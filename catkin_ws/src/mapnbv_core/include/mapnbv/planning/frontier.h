#pragma once
// Frontier multi-agent baseline (Aleotti et al. 2014, as modified in the Pred-NBV / MAP-NBV
// papers): frontier voxels of the scene OctoMap near the observed target object, view-sphere
// candidates whose orientation faces the centre of the observed target cloud, each scored by the
// unknown voxels near the object it would see (volumetric gain). Within one round, robots decide
// in id order and each takes the best remaining pose at least d_min away from the poses chosen
// before it in that round (rankFrontierCandidates gives the order; the caller plans paths in that
// order and takes the first reachable one). The stopping rule is the planners' usual one: a
// robot whose ranking is empty (nothing unknown in view) holds position.
//
// Voxel conventions: a voxel is "inside" a region when its centre lies in the (closed) box; all
// voxels are the OctoMap's finest ones (pruned leaves are expanded).
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/planning/candidate_views.h"
#include "mapnbv/sensing/camera_model.h"

namespace mapnbv {

struct FrontierConfig {
  // Metres: frontiers and unknown voxels count only inside the observed object's axis-aligned
  // bounding box grown by this on every side.
  double region_margin = 2.0;
  // View-sphere radius = max(min_sphere_radius, factor * d_max), d_max = largest distance of an
  // observed point from the observed centre.
  double sphere_radius_factor = 1.5;
  double min_sphere_radius = 1.0;  // metres (keeps the sphere usable for a one-point cloud)
  double azimuth_step_deg = 30.0;  // (0, 360]
  // View-sphere rings: elevation of the position seen from the centre, each in (-90, 90).
  std::vector<double> elevations_deg = {-15.0, 0.0, 15.0};
  double min_height = 0.5;     // candidates below ground_height + min_height are dropped (>= 0)
  double ground_height = 0.0;  // metres, world z of the ground
  // d_min, metres, between poses chosen in one round; <= 0: 0.5 * sphere radius.
  double min_separation = 0.0;
  int ray_subsample = 16;  // cast one ray every N camera pixels in each direction, [1, 4096]
  bool pitch_to_centre = false;  // false: yaw-only views (as the paper's drones); true: look at the centre

  // Keys as the field names (elevations_deg: a list of numbers), range-checked; the caller
  // rejects unknown keys (so this map can share a reader with other settings).
  static FrontierConfig fromConfig(ConfigReader& reader);
  // d_min for a view sphere of radius `sphere_radius`.
  double effectiveMinSeparation(double sphere_radius) const {
    return min_separation > 0.0 ? min_separation : 0.5 * sphere_radius;
  }
};

// Where the baseline works for one observed target cloud.
struct FrontierGeometry {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mean of the observed points
  double sphere_radius = 0.0;
  Eigen::AlignedBox3d region;  // observed bounding box grown by region_margin
  double min_separation = 0.0;  // effective d_min
};
// Throws InputError on an empty cloud.
FrontierGeometry frontierGeometry(const PointCloud& observed, const FrontierConfig& config);

// Frontier voxels: centres of known-free voxels (finest resolution) with at least one unknown
// 6-neighbour, whose centre lies inside `region`. Ordered by z, then y, then x (x fastest), so
// the result is deterministic. An empty region gives no frontiers.
std::vector<Eigen::Vector3d> extractFrontierVoxels(const SceneOccupancy& map, const Eigen::AlignedBox3d& region);

// View-sphere candidates around the observed cloud's centre: one ring per elevation, one view
// every azimuth_step_deg (starting at azimuth 0 = +x), radius as frontierGeometry; views below
// ground_height + min_height are dropped. Yaw faces the centre; pitch is 0, or with
// pitch_to_centre the body x axis points at the centre (pitch > 0 looks down). Throws InputError
// on an empty cloud.
std::vector<CandidateView> frontierCandidateViews(const PointCloud& observed, const FrontierConfig& config);

struct FrontierScore {
  std::size_t unknown_seen = 0;       // distinct unknown voxels inside the region the rays traverse
  std::size_t frontiers_in_view = 0;  // frontier voxels in FOV and range and not occluded
};

// Volumetric gain of a camera pose (T_world_camera: optical frame, z forward, x right, y down).
// One ray through every ray_subsample-th pixel in each direction (the centre pixel of each
// ray_subsample x ray_subsample tile). Each ray is clipped to the region's voxel extent and to
// the camera's max range (a depth, as CameraModel::inView), then traversed voxel by voxel
// (Amanatides-Woo in OctoMap key space, as computeRayKeys/castRay) from the camera: it stops at
// the first occupied voxel anywhere along it (obstacles outside the region occlude too); unknown
// voxels do not occlude. Unknown voxels inside the region that end beyond min_range are counted
// once each. frontiers_in_view: frontiers (as extractFrontierVoxels) that CameraModel::inView
// accepts and that lie in front of the first occupied voxel of their tile's ray (a z-buffer at
// the ray-subsample resolution, tolerance half a voxel), so this is approximate at tile edges.
// Thread-safe for concurrent calls on the same const map (const OctoMap look-ups only, all
// scratch memory is local). Throws std::invalid_argument when ray_subsample < 1.
FrontierScore scoreFrontierView(const SceneOccupancy& map, const CameraModel& camera, const Transform& T_world_camera,
                                const Eigen::AlignedBox3d& region, const std::vector<Eigen::Vector3d>& frontiers,
                                int ray_subsample);

// Order of preference of the multi-agent baseline for one robot: indices of the candidates with
// unknown_seen > 0 whose position is at least min_separation (metres, <= 0: no exclusion) from
// every position in `taken` (the poses chosen earlier this round by lower-id robots), by
// decreasing unknown_seen, ties by more frontiers in view, then smaller index. Empty: nothing
// left to see (the robot holds position). Throws std::invalid_argument when the sizes differ.
std::vector<int> rankFrontierCandidates(const std::vector<CandidateView>& views,
                                        const std::vector<FrontierScore>& scores,
                                        const std::vector<Eigen::Vector3d>& taken, double min_separation);

}  // namespace mapnbv
