#pragma once
// Fusion of a robot's own observations and those received from its communication neighbours
// (paper Algorithm 1, line 5): one voxel-filtered object cloud S (deduplicated by voxel key) and
// an OctoMap of the whole scene. Each observation is integrated once, however often a relay
// delivers it.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <utility>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/mapping/voxel_cloud.h"

namespace mapnbv {

struct Observation {
  int robot_id = 0;
  std::uint64_t sequence = 0;
  double stamp = 0.0;
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();
  PointCloud object_points;
  PointCloud scene_points;
  PointCloud free_ray_ends;
};

struct FusionConfig {
  // Sizes relative to the object size by default (voxel_size = voxel_size_ratio * object_size);
  // an explicit voxel_size > 0 wins.
  double object_size = 20.0;  // metres: expected size of the object of interest
  double voxel_size = 0.0;
  double voxel_size_ratio = 0.01;
  double octomap_resolution = 0.0;
  double octomap_resolution_ratio = 0.02;
  double octomap_max_range = 0.0;  // 0: 3 * object_size

  double effectiveVoxelSize() const { return voxel_size > 0 ? voxel_size : voxel_size_ratio * object_size; }
  double effectiveOctomapResolution() const {
    return octomap_resolution > 0 ? octomap_resolution : octomap_resolution_ratio * object_size;
  }
  double effectiveOctomapMaxRange() const { return octomap_max_range > 0 ? octomap_max_range : 3.0 * object_size; }

  // Reads the keys above; does not reject unknown keys (callers embed it in larger maps).
  static FusionConfig fromConfig(ConfigReader& reader);
};

class ObservationFusion {
 public:
  explicit ObservationFusion(const FusionConfig& config);

  // Returns false (and changes nothing) for an observation already integrated.
  bool integrate(const Observation& obs);
  bool hasIntegrated(int robot_id, std::uint64_t sequence) const;

  const VoxelCloud& objectCloud() const { return object_; }
  const SceneOccupancy& occupancy() const { return *occupancy_; }
  std::size_t pointsSeen() const { return object_.size(); }
  // Observations integrated per robot id.
  const std::map<int, std::uint32_t>& observationsPerRobot() const { return per_robot_; }
  // Highest capture sequence integrated per robot id (observations missed while out of range
  // leave gaps in the counts; the latest sequence says how recent a neighbour's data is).
  const std::map<int, std::uint64_t>& latestSequencePerRobot() const { return latest_; }
  // Every (robot id, capture sequence) integrated, sorted.
  const std::set<std::pair<int, std::uint64_t>>& integrated() const { return integrated_; }
  const FusionConfig& config() const { return config_; }

 private:
  FusionConfig config_;
  VoxelCloud object_;
  std::unique_ptr<SceneOccupancy> occupancy_;
  std::set<std::pair<int, std::uint64_t>> integrated_;
  std::map<int, std::uint32_t> per_robot_;
  std::map<int, std::uint64_t> latest_;
};

}  // namespace mapnbv
