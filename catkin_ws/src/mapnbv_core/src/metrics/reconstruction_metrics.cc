#include "mapnbv/metrics/reconstruction_metrics.h"

#include <nanoflann.hpp>

#include <cmath>
#include <limits>

namespace mapnbv {

namespace {
struct CloudAdaptor {
  const PointCloud* pts;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*pts)[i][static_cast<int>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const { return false; }
};
using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, CloudAdaptor>, CloudAdaptor, 3>;
}  // namespace

struct NearestNeighbors::Impl {
  PointCloud points;
  CloudAdaptor adaptor{nullptr};
  std::unique_ptr<KdTree> tree;
};

NearestNeighbors::NearestNeighbors(const PointCloud& points) : impl_(new Impl) {
  impl_->points = points;
  impl_->adaptor.pts = &impl_->points;
  if (!impl_->points.empty()) {
    impl_->tree = std::make_unique<KdTree>(3, impl_->adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    impl_->tree->buildIndex();
  }
}

NearestNeighbors::~NearestNeighbors() = default;

bool NearestNeighbors::empty() const { return !impl_->tree; }

float NearestNeighbors::squaredDistance(const Point& q) const {
  if (!impl_->tree) return std::numeric_limits<float>::infinity();
  std::size_t index = 0;
  float d2 = 0.f;
  nanoflann::KNNResultSet<float> result(1);
  result.init(&index, &d2);
  impl_->tree->findNeighbors(result, q.data(), nanoflann::SearchParams());
  return d2;
}

std::vector<float> NearestNeighbors::kNearestSquared(const Point& q, int k) const {
  if (!impl_->tree || k <= 0) return {};
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(k), impl_->points.size());
  std::vector<std::size_t> index(n);
  std::vector<float> d2(n);
  nanoflann::KNNResultSet<float> result(n);
  result.init(index.data(), d2.data());
  impl_->tree->findNeighbors(result, q.data(), nanoflann::SearchParams());
  d2.resize(result.size());
  return d2;
}

void directionalChamfer(const PointCloud& from, const PointCloud& to, double* cd_l2, double* cd_mean) {
  if (to.empty() || from.empty()) {
    *cd_l2 = *cd_mean = std::numeric_limits<double>::infinity();
    return;
  }
  NearestNeighbors nn(to);
  double sum2 = 0.0, sum = 0.0;
#pragma omp parallel for reduction(+ : sum2, sum)
  for (long i = 0; i < static_cast<long>(from.size()); ++i) {
    const double d2 = nn.squaredDistance(from[i]);
    sum2 += d2;
    sum += std::sqrt(d2);
  }
  *cd_l2 = sum2 / from.size();
  *cd_mean = sum / from.size();
}

double coverageFraction(const PointCloud& ground_truth, const PointCloud& observed, double threshold) {
  if (ground_truth.empty() || observed.empty()) return 0.0;
  NearestNeighbors nn(observed);
  const float t2 = static_cast<float>(threshold * threshold);
  long covered = 0;
#pragma omp parallel for reduction(+ : covered)
  for (long i = 0; i < static_cast<long>(ground_truth.size()); ++i)
    if (nn.squaredDistance(ground_truth[i]) <= t2) ++covered;
  return static_cast<double>(covered) / ground_truth.size();
}

FScore fScore(const PointCloud& ground_truth, const PointCloud& cloud, double threshold) {
  FScore f;
  if (ground_truth.empty() || cloud.empty()) return f;
  f.recall = coverageFraction(ground_truth, cloud, threshold);
  f.precision = coverageFraction(cloud, ground_truth, threshold);
  f.fscore = f.precision + f.recall > 0 ? 2 * f.precision * f.recall / (f.precision + f.recall) : 0.0;
  return f;
}

ReconstructionMetrics evaluateReconstruction(const PointCloud& ground_truth, const PointCloud& observed,
                                             std::size_t points_seen, double object_size, double coverage_threshold,
                                             double strict_threshold) {
  ReconstructionMetrics m;
  m.points_seen = points_seen;
  m.object_size = object_size > 0.0 ? object_size : 1.0;
  m.coverage_threshold = coverage_threshold;
  directionalChamfer(ground_truth, observed, &m.cd_l2, &m.cd_mean);
  m.coverage = coverageFraction(ground_truth, observed, coverage_threshold);
  m.cd_l2_normalized = m.cd_l2 / (m.object_size * m.object_size);
  m.cd_mean_normalized = m.cd_mean / m.object_size;
  if (strict_threshold > 0.0) {
    m.strict_threshold = strict_threshold;
    const FScore f = fScore(ground_truth, observed, strict_threshold);
    m.coverage_strict = f.recall;
    m.precision_strict = f.precision;
    m.fscore_strict = f.fscore;
    double mean = 0.0;
    directionalChamfer(observed, ground_truth, &m.cd_l2_accuracy, &mean);
  }
  return m;
}

}  // namespace mapnbv
