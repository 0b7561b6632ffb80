#include "mapnbv/mapping/voxel_cloud.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mapnbv {

VoxelCloud::VoxelCloud(double voxel_size) : voxel_size_(voxel_size) {
  if (!(voxel_size > 0.0) || !std::isfinite(voxel_size))
    throw std::invalid_argument("VoxelCloud: voxel size must be positive, got " + std::to_string(voxel_size));
}

VoxelKey VoxelCloud::keyOf(const Point& p) const {
  return VoxelKey(static_cast<int>(std::floor(p.x() / voxel_size_)), static_cast<int>(std::floor(p.y() / voxel_size_)),
                  static_cast<int>(std::floor(p.z() / voxel_size_)));
}

Point VoxelCloud::centreOf(const VoxelKey& k) const {
  return ((k.cast<double>().array() + 0.5) * voxel_size_).matrix().cast<float>();
}

std::size_t VoxelCloud::insert(const Point& p) {
  if (!p.allFinite()) return 0;
  Cell& c = voxels_[keyOf(p)];
  c.sum += p.cast<double>();
  return ++c.count == 1 ? 1 : 0;
}

std::size_t VoxelCloud::insert(const PointCloud& points) {
  std::size_t added = 0;
  for (const auto& p : points) added += insert(p);
  return added;
}

PointCloud VoxelCloud::points() const {
  // Sorted by key: the order (and so everything downstream, e.g. the convex hulls of hidden
  // point removal) does not depend on the order observations arrived in.
  std::vector<std::pair<VoxelKey, const Cell*>> cells;
  cells.reserve(voxels_.size());
  for (const auto& kv : voxels_) cells.emplace_back(kv.first, &kv.second);
  std::sort(cells.begin(), cells.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.first.data(), a.first.data() + 3, b.first.data(), b.first.data() + 3);
  });
  PointCloud out;
  out.reserve(cells.size());
  for (const auto& c : cells) out.push_back((c.second->sum / c.second->count).cast<float>());
  return out;
}

PointCloud voxelDownsample(const PointCloud& points, double voxel_size) {
  VoxelCloud v(voxel_size);
  v.insert(points);
  return v.points();
}

}  // namespace mapnbv
