#include "mapnbv/completion/normalization.h"

#include <cmath>

#include "mapnbv/common/errors.h"

namespace mapnbv {

Normalization computeNormalization(const PointCloud& partial) {
  if (partial.empty()) throw InputError("partial cloud", "is empty: cannot normalise");
  Eigen::AlignedBox3f box;
  for (const auto& p : partial) {
    if (!p.allFinite()) throw InputError("partial cloud", "has a non-finite point");
    box.extend(p);
  }
  Normalization n;
  n.centre = box.center();
  double max_sq = 0.0;
  for (const auto& p : partial) max_sq = std::max(max_sq, static_cast<double>((p - n.centre).squaredNorm()));
  const double scale = std::sqrt(max_sq);
  if (!(scale > 1e-9))
    throw InputError("partial cloud", "has zero extent (all " + std::to_string(partial.size()) +
                                          " points coincide): cannot normalise");
  n.scale = static_cast<float>(scale);
  return n;
}

PointCloud normalize(const PointCloud& points, const Normalization& n) {
  PointCloud out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back((p - n.centre) / n.scale);
  return out;
}

PointCloud denormalize(const PointCloud& points, const Normalization& n) {
  PointCloud out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(p * n.scale + n.centre);
  return out;
}

}  // namespace mapnbv
