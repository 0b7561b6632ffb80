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

namespace {
constexpr double kFixedPointScale = 1048576.0;  // 2^20 steps per voxel
}  // namespace

std::size_t VoxelCloud::insert(const Point& p) {
  if (!p.allFinite()) return 0;
  const VoxelKey k = keyOf(p);
  Cell& c = voxels_[k];
  for (int i = 0; i < 3; ++i) {
    const double offset = (static_cast<double>(p[i]) - k[i] * voxel_size_) / voxel_size_;  // [0, 1)
    c.sum[i] += std::llround(std::clamp(offset, 0.0, 1.0) * kFixedPointScale);
  }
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
  for (const auto& c : cells) {
    Point p;
    for (int i = 0; i < 3; ++i)
      p[i] = static_cast<float>((c.first[i] + static_cast<double>(c.second->sum[i]) / (c.second->count * kFixedPointScale)) *
                                voxel_size_);
    out.push_back(p);
  }
  return out;
}

PointCloud voxelDownsample(const PointCloud& points, double voxel_size) {
  VoxelCloud v(voxel_size);
  v.insert(points);
  return v.points();
}

}  // namespace mapnbv
