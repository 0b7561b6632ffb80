#pragma once
// OctoMap of the whole scene (object and obstacles) built by ray insertion at the sensor
// origin, so free, occupied and unknown space are distinguished (the planner needs all three).
#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "mapnbv/common/types.h"

namespace mapnbv {

enum class Occupancy { kUnknown, kFree, kOccupied };

class SceneOccupancy {
 public:
  explicit SceneOccupancy(double resolution, double max_range = -1.0);

  double resolution() const { return tree_->getResolution(); }
  // Hits become occupied, the cells between origin and hit free. `free_ends` are end points of
  // rays that returned nothing (free up to there, nothing occupied).
  void insertScan(const Eigen::Vector3d& origin, const PointCloud& hits,
                  const PointCloud& free_ends = {});
  Occupancy query(const Eigen::Vector3d& p) const;
  // True when an occupied cell lies within `radius` of p (radius 0: p's own cell is occupied).
  bool occupiedWithin(const Eigen::Vector3d& p, double radius) const;
  std::size_t numOccupied() const;
  PointCloud occupiedCentres() const;

  // Binary (free/occupied) serialisation, as octomap_msgs does with writeBinary.
  std::string toBinary() const;
  static std::unique_ptr<SceneOccupancy> fromBinary(const std::string& data, double resolution);
  const octomap::OcTree& tree() const { return *tree_; }
  octomap::OcTree& tree() { return *tree_; }

 private:
  std::unique_ptr<octomap::OcTree> tree_;
  double max_range_;
};

// The points of `points` that the map does not know to be free (occupied or unknown): what
// observation has not refuted of a prediction.
PointCloud notKnownFree(const PointCloud& points, const SceneOccupancy& map);

}  // namespace mapnbv
