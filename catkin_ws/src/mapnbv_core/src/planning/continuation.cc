#include "mapnbv/planning/continuation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace mapnbv {

namespace {

// One side (up = +1: the top, -1: the bottom): the continued points, or none.
void continueSide(const PointCloud& observed, double edge, double end, double predicted_edge, int up,
                  const SceneOccupancy& map, const ContinuationConfig& c, PointCloud* out) {
  const double v = c.voxel_size;
  if (up * (end - edge) < 2.0 * v) return;            // no room (the ground)
  if (up * (end - predicted_edge) < 2.0 * v) return;  // the prediction itself goes on that far
  // The layer: one point per voxel column within 2 voxels of the edge. Ordered by column, so the
  // continued points come in the same order whatever the standard library's hashing.
  const auto column = [v](float c) { return static_cast<int>(std::floor(c / v)); };
  std::map<std::pair<int, int>, Point> columns;
  for (const auto& p : observed) {
    if (up * (edge - p.z()) > 2.0 * v) continue;
    const std::pair<int, int> key(column(p.x()), column(p.y()));
    auto it = columns.find(key);
    if (it == columns.end() || up * (p.z() - it->second.z()) > 0.0) columns[key] = p;  // the outermost
  }
  if (columns.empty()) return;
  std::vector<Point> open;
  for (const auto& kv : columns) {
    const Eigen::Vector3d beyond = kv.second.cast<double>() + Eigen::Vector3d(0, 0, up * 2.0 * map.resolution());
    if (map.query(beyond) == Occupancy::kUnknown) open.push_back(kv.second);
  }
  if (2 * open.size() < columns.size()) return;  // mostly seen past: the object ends there
  for (const auto& p : open)
    for (double dz = 2.0 * v; up * (p.z() + up * dz - end) <= 0.0; dz += 2.0 * v)
      out->emplace_back(p.x(), p.y(), static_cast<float>(p.z() + up * dz));
}

}  // namespace

PointCloud cutOffContinuation(const PointCloud& observed, const PointCloud& predicted, const SceneOccupancy& map,
                              const ContinuationConfig& c) {
  PointCloud out;
  if (!(c.of_height > 0.0) || observed.empty()) return out;
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (const auto& p : observed) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  const double height = hi - lo;
  if (height < 2.0 * c.voxel_size) return out;
  float plo = lo, phi = hi;
  for (const auto& p : predicted) plo = std::min(plo, p.z()), phi = std::max(phi, p.z());
  double top = hi + c.of_height * height, bottom = std::max(c.ground_height + c.voxel_size, lo - c.of_height * height);
  if (c.object_size > 0.0) top = std::min(top, lo + c.object_size), bottom = std::max(bottom, hi - c.object_size);
  continueSide(observed, hi, top, phi, +1, map, c, &out);
  continueSide(observed, lo, bottom, plo, -1, map, c, &out);
  return out;
}

}  // namespace mapnbv
