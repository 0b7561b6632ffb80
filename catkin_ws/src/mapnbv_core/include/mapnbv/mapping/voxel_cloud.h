#pragma once
// Voxel-filtered point cloud: one point per occupied voxel key, so fusing the same surface seen
// by several robots (or twice) does not count it twice. |S| in the paper = size().
#include <cstdint>
#include <unordered_map>

#include "mapnbv/common/types.h"

namespace mapnbv {

using VoxelKey = Eigen::Vector3i;

struct VoxelKeyHash {
  std::size_t operator()(const VoxelKey& k) const {
    // Large primes (Teschner et al. 2003 spatial hashing).
    return static_cast<std::size_t>(k.x()) * 73856093u ^ static_cast<std::size_t>(k.y()) * 19349663u ^
           static_cast<std::size_t>(k.z()) * 83492791u;
  }
};

class VoxelCloud {
 public:
  explicit VoxelCloud(double voxel_size = 0.1);

  double voxelSize() const { return voxel_size_; }
  VoxelKey keyOf(const Point& p) const;
  Point centreOf(const VoxelKey& k) const;

  // Insert points; non-finite points are ignored. Returns how many voxels were new.
  std::size_t insert(const PointCloud& points);
  std::size_t insert(const Point& p);
  bool contains(const Point& p) const { return voxels_.count(keyOf(p)) > 0; }
  bool containsKey(const VoxelKey& k) const { return voxels_.count(k) > 0; }
  std::size_t size() const { return voxels_.size(); }
  bool empty() const { return voxels_.empty(); }
  void clear() { voxels_.clear(); }

  // One representative per voxel: the mean of the points that fell into it. The sums are in
  // fixed point (offsets in the voxel, 2^-20 voxel units), so the mean is exactly the same
  // whatever order the points (a team's observations) arrived in.
  PointCloud points() const;
  template <typename F>
  void forEachKey(F&& f) const {
    for (const auto& kv : voxels_) f(kv.first);
  }

 private:
  struct Cell {
    Eigen::Matrix<std::int64_t, 3, 1> sum = Eigen::Matrix<std::int64_t, 3, 1>::Zero();
    std::uint32_t count = 0;
  };
  double voxel_size_;
  std::unordered_map<VoxelKey, Cell, VoxelKeyHash> voxels_;
};

// Voxel-downsample a cloud (one mean point per voxel).
PointCloud voxelDownsample(const PointCloud& points, double voxel_size);

}  // namespace mapnbv
