#pragma once
// Reconstruction quality against ground truth (evaluation only):
// - points seen: voxel count of the fused object cloud (the paper's |S|);
// - directional Chamfer distance from ground truth to observed: CD-l2 = mean over ground-truth
//   points of the squared distance to the nearest observed point, and the mean (unsquared)
//   distance;
// - coverage: fraction of ground-truth points within `threshold` of the observed cloud.
// Distances are in metres; the *_normalized variants divide by the object size (squared for
// CD-l2), so objects of different sizes compare.
#include <memory>
#include <vector>

#include "mapnbv/common/types.h"

namespace mapnbv {

// Nearest-neighbour index over a cloud (k-d tree).
class NearestNeighbors {
 public:
  explicit NearestNeighbors(const PointCloud& points);
  ~NearestNeighbors();
  bool empty() const;
  // Squared distance to the nearest point; +inf if the cloud is empty.
  float squaredDistance(const Point& query) const;
  // Squared distances to the k nearest points, ascending (fewer when the cloud is smaller).
  std::vector<float> kNearestSquared(const Point& query, int k) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct ReconstructionMetrics {
  std::size_t points_seen = 0;
  double cd_l2 = 0.0;       // m^2
  double cd_mean = 0.0;     // m
  double coverage = 0.0;    // [0, 1]
  double cd_l2_normalized = 0.0;
  double cd_mean_normalized = 0.0;
  double object_size = 1.0; // m, used for the normalisation
  double coverage_threshold = 0.0;  // m
  // At a strict tolerance (1% of the object size by default: the fusion voxel), where views
  // still separate: coverage (recall), precision, F-score, and the other Chamfer direction
  // (observed -> ground truth: how wrong what was seen is). Zero when not asked for.
  double strict_threshold = 0.0;    // m
  double coverage_strict = 0.0, precision_strict = 0.0, fscore_strict = 0.0;
  double cd_l2_accuracy = 0.0;      // m^2, observed -> ground truth
};

// `observed` may be empty: distances are then +inf and coverage 0. strict_threshold > 0 adds
// the strict metrics.
ReconstructionMetrics evaluateReconstruction(const PointCloud& ground_truth, const PointCloud& observed,
                                             std::size_t points_seen, double object_size,
                                             double coverage_threshold, double strict_threshold = 0.0);

// Directional CD-l2 and mean distance from `from` to `to`.
void directionalChamfer(const PointCloud& from, const PointCloud& to, double* cd_l2, double* cd_mean);
double coverageFraction(const PointCloud& ground_truth, const PointCloud& observed, double threshold);

// F-score at distance `threshold` (Tatarchenko et al. 2019, the completion literature's
// standard): precision = fraction of `cloud` within threshold of the ground truth, recall =
// fraction of the ground truth within threshold of `cloud`, F = 2PR / (P + R).
struct FScore {
  double precision = 0.0, recall = 0.0, fscore = 0.0;
};
FScore fScore(const PointCloud& ground_truth, const PointCloud& cloud, double threshold);

}  // namespace mapnbv
