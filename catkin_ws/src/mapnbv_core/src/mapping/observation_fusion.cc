#include "mapnbv/mapping/observation_fusion.h"

namespace mapnbv {

FusionConfig FusionConfig::fromConfig(ConfigReader& r) {
  FusionConfig c;
  r.get("object_size", &c.object_size);
  r.get("voxel_size", &c.voxel_size);
  r.get("voxel_size_ratio", &c.voxel_size_ratio);
  r.get("octomap_resolution", &c.octomap_resolution);
  r.get("octomap_resolution_ratio", &c.octomap_resolution_ratio);
  r.get("octomap_max_range", &c.octomap_max_range);
  r.checkPositive("object_size", c.object_size);
  r.checkNonNegative("voxel_size", c.voxel_size);
  r.checkPositive("voxel_size_ratio", c.voxel_size_ratio);
  r.checkNonNegative("octomap_resolution", c.octomap_resolution);
  r.checkPositive("octomap_resolution_ratio", c.octomap_resolution_ratio);
  r.checkNonNegative("octomap_max_range", c.octomap_max_range);
  return c;
}

ObservationFusion::ObservationFusion(const FusionConfig& config)
    : config_(config),
      object_(config.effectiveVoxelSize()),
      occupancy_(new SceneOccupancy(config.effectiveOctomapResolution(), config.effectiveOctomapMaxRange())) {}

bool ObservationFusion::hasIntegrated(int robot_id, std::uint64_t sequence) const {
  return integrated_.count({robot_id, sequence}) > 0;
}

bool ObservationFusion::integrate(const Observation& obs) {
  if (!integrated_.insert({obs.robot_id, obs.sequence}).second) return false;
  object_.insert(obs.object_points);
  if (obs.sensor_origin.allFinite()) occupancy_->insertScan(obs.sensor_origin, obs.scene_points, obs.free_ray_ends);
  ++per_robot_[obs.robot_id];
  auto it = latest_.find(obs.robot_id);
  if (it == latest_.end() || obs.sequence > it->second) latest_[obs.robot_id] = obs.sequence;
  return true;
}

}  // namespace mapnbv
