#include "mapnbv/completion/prediction_filter.h"

#include <algorithm>
#include <cmath>

#include "mapnbv/metrics/reconstruction_metrics.h"

namespace mapnbv {
namespace {

// The observed voxels as a dense grid over the observation's box, grown by two cells; cells
// coarser than `voxel` where that box would exceed kMaxCells a side.
class ObservedGrid {
 public:
  ObservedGrid(const PointCloud& observed, const Eigen::AlignedBox3f& box, float voxel) {
    constexpr int kMaxCells = 256;
    cell_ = std::max(voxel, box.sizes().maxCoeff() / (kMaxCells - 4));
    origin_ = box.min() - Eigen::Vector3f::Constant(2.f * cell_);
    for (int a = 0; a < 3; ++a) dims_[a] = static_cast<int>(std::ceil(box.sizes()[a] / cell_)) + 4;
    occupied_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2], 0);
    for (const auto& p : observed) {
      int i, j, k;
      if (cellOf(p, &i, &j, &k)) occupied_[index(i, j, k)] = 1;
    }
  }

  // How many of the 26 directions (cube neighbours) a ray from p leaves the grid in without
  // meeting an observed cell; counting stops above `enough`.
  int openDirections(const Point& p, int enough) const {
    int open = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          // Half-cell steps: a ray cannot cross a face-connected layer of cells between two.
          const Eigen::Vector3f step = Eigen::Vector3f(dx, dy, dz).normalized() * (0.5f * cell_);
          Eigen::Vector3f q = p;
          bool blocked = false;
          int i, j, k;
          while (cellOf(q, &i, &j, &k)) {
            if (occupied_[index(i, j, k)]) {
              blocked = true;
              break;
            }
            q += step;
          }
          if (!blocked && ++open > enough) return open;
        }
    return open;
  }

 private:
  bool cellOf(const Point& p, int* i, int* j, int* k) const {
    const Eigen::Vector3f c = (p - origin_) / cell_;
    *i = static_cast<int>(std::floor(c.x()));
    *j = static_cast<int>(std::floor(c.y()));
    *k = static_cast<int>(std::floor(c.z()));
    return *i >= 0 && *j >= 0 && *k >= 0 && *i < dims_[0] && *j < dims_[1] && *k < dims_[2];
  }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * dims_[1] + j) * dims_[0] + i;
  }

  float cell_;
  Eigen::Vector3f origin_;
  int dims_[3];
  std::vector<char> occupied_;
};

}  // namespace

PredictionFilterConfig PredictionFilterConfig::fromConfig(ConfigReader& r) {
  PredictionFilterConfig c;
  r.get("enabled", &c.enabled);
  r.get("observed_radius", &c.observed_radius);
  r.get("max_error", &c.max_error);
  r.get("outlier_neighbours", &c.outlier_neighbours);
  r.get("outlier_factor", &c.outlier_factor);
  r.get("extent_margin", &c.extent_margin);
  r.get("enclosed_max_open", &c.enclosed_max_open);
  r.checkRange("enclosed_max_open", c.enclosed_max_open, -1, 25);
  r.checkNonNegative("observed_radius", c.observed_radius);
  r.checkNonNegative("max_error", c.max_error);
  r.checkRange("outlier_neighbours", c.outlier_neighbours, 0, 256);
  r.checkPositive("outlier_factor", c.outlier_factor);
  return c;
}

PointCloud filterPrediction(const PointCloud& observed, const PointCloud& predicted, const std::vector<float>* errors,
                            const PredictionFilterConfig& c, FilterStats* stats) {
  FilterStats s;
  s.raw = predicted.size();
  PointCloud out = observed;
  if (observed.empty()) return predicted;  // nothing to be consistent with
  Eigen::AlignedBox3f box;
  for (const auto& p : observed) box.extend(p);
  // Where an object of this size that contains the observation can reach (see the header).
  const float size = static_cast<float>(c.object_size > 0.0 ? c.object_size : box.sizes().maxCoeff());
  const Eigen::Vector3f reach = Eigen::Vector3f::Constant(size * static_cast<float>(1.0 + c.extent_margin));
  // An observation wider than the given size (a size set too small): never cut into it.
  const Eigen::AlignedBox3f bound((box.max() - reach).cwiseMin(box.min()), (box.min() + reach).cwiseMax(box.max()));
  const NearestNeighbors seen(observed);
  const float r2 = static_cast<float>(std::pow(c.observed_radius * c.voxel_size, 2));
  PointCloud missing;  // predicted points where nothing was observed
  missing.reserve(predicted.size());
  for (std::size_t i = 0; i < predicted.size(); ++i) {
    const Point& p = predicted[i];
    if (!p.allFinite()) continue;
    if (seen.squaredDistance(p) <= r2) {
      ++s.near_observed;
      continue;
    }
    if (errors && c.max_error > 0.0 && i < errors->size() && (*errors)[i] > c.max_error) {
      ++s.uncertain;
      continue;
    }
    if (c.extent_margin >= 0.0 && !bound.contains(p)) {
      ++s.outside_extent;
      continue;
    }
    missing.push_back(p);
  }
  if (c.enclosed_max_open >= 0 && !missing.empty()) {
    const ObservedGrid grid(observed, box, static_cast<float>(c.voxel_size));
    PointCloud kept;
    kept.reserve(missing.size());
    for (const auto& p : missing)
      if (grid.openDirections(p, c.enclosed_max_open) > c.enclosed_max_open) kept.push_back(p);
      else ++s.enclosed;
    missing.swap(kept);
  }
  if (c.outlier_neighbours > 0 && static_cast<int>(missing.size()) > c.outlier_neighbours) {
    // Strays: far from their own neighbours, relative to the typical spacing of the prediction.
    const NearestNeighbors nn(missing);
    std::vector<double> mean_d(missing.size());
    for (std::size_t i = 0; i < missing.size(); ++i) {
      const std::vector<float> d2 = nn.kNearestSquared(missing[i], c.outlier_neighbours + 1);  // includes itself
      double m = 0;
      for (std::size_t k = 1; k < d2.size(); ++k) m += std::sqrt(d2[k]);
      mean_d[i] = d2.size() > 1 ? m / (d2.size() - 1) : 0.0;
    }
    std::vector<double> sorted = mean_d;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double limit = c.outlier_factor * sorted[sorted.size() / 2];
    PointCloud kept;
    kept.reserve(missing.size());
    for (std::size_t i = 0; i < missing.size(); ++i)
      if (mean_d[i] <= limit) kept.push_back(missing[i]);
      else ++s.outliers;
    missing.swap(kept);
  }
  s.kept = missing.size();
  out.insert(out.end(), missing.begin(), missing.end());
  if (stats) *stats = s;
  return out;
}

}  // namespace mapnbv
