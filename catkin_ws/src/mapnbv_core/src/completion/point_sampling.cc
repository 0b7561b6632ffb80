#include "mapnbv/completion/point_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>

#include "mapnbv/common/errors.h"

namespace mapnbv {

namespace {
void check(const PointCloud& in, int n) {
  if (in.empty()) throw InputError("point cloud", "is empty: cannot resample to " + std::to_string(n) + " points");
  if (n <= 0) throw InputError("point cloud", "requested sample count must be positive, got " + std::to_string(n));
}

// Index in [0, size) from raw 64-bit draws (no std::uniform_int_distribution: its algorithm is
// implementation-defined, and the data must not change with the standard library).
std::size_t drawIndex(std::mt19937_64& rng, std::size_t size) { return static_cast<std::size_t>(rng() % size); }

PointCloud padded(const PointCloud& in, int n, std::mt19937_64& rng) {
  PointCloud out(in);
  out.reserve(n);
  while (static_cast<int>(out.size()) < n) out.push_back(in[drawIndex(rng, in.size())]);
  return out;
}
}  // namespace

PointCloud farthestPointSample(const PointCloud& in_any_order, int n, std::uint64_t seed) {
  check(in_any_order, n);
  std::mt19937_64 rng(seed);
  if (in_any_order.size() <= static_cast<std::size_t>(n)) return padded(in_any_order, n, rng);
  // The subset is a function of the point set, not of its order: fused clouds hold the same
  // points in another order when observations arrive in another order (ROS vs the batch
  // runner), and the start is drawn by position. (Padding only repeats points, which a
  // max-pooling encoder does not see.) NaNs sort last, so the order is strict and weak.
  PointCloud in(in_any_order);
  const auto less = [](float a, float b) { return (!std::isnan(a) && std::isnan(b)) || a < b; };
  std::sort(in.begin(), in.end(), [&less](const Point& a, const Point& b) {
    for (int k = 0; k < 3; ++k) {
      if (less(a[k], b[k])) return true;
      if (less(b[k], a[k])) return false;
    }
    return false;
  });
  const std::size_t N = in.size();

  PointCloud out;
  out.reserve(n);
  std::vector<float> dist(N, std::numeric_limits<float>::infinity());
  std::size_t current = drawIndex(rng, N);
  for (int k = 0; k < n; ++k) {
    const Point c = in[current];
    out.push_back(c);
    dist[current] = -1.f;  // chosen: never picked again
    std::size_t best = 0;
    float best_d = -std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < N; ++i) {
      float d = dist[i];
      if (d >= 0.f) {
        const float di = (in[i] - c).squaredNorm();
        if (di < d) dist[i] = d = di;
      }
      if (d > best_d) {
        best_d = d;
        best = i;
      }
    }
    current = best;
  }
  return out;
}

PointCloud randomSubset(const PointCloud& in, int n, std::uint64_t seed) {
  check(in, n);
  std::mt19937_64 rng(seed);
  const std::size_t N = in.size();
  if (N <= static_cast<std::size_t>(n)) return padded(in, n, rng);
  std::vector<std::size_t> idx(N);
  std::iota(idx.begin(), idx.end(), 0);
  PointCloud out;
  out.reserve(n);
  for (int k = 0; k < n; ++k) {
    const std::size_t j = k + drawIndex(rng, N - k);
    std::swap(idx[k], idx[j]);
    out.push_back(in[idx[k]]);
  }
  return out;
}

}  // namespace mapnbv
