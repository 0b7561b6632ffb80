#include "mapnbv/completion/point_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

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

// Farthest point sampling's points regrouped into spatial blocks, each a contiguous range of
// `pts` (its members' ascending input indices in `index`) with the members' bounding box and
// the farthest member from the chosen set so far (max_d at position arg).
struct Blocks {
  struct Block {
    std::size_t begin = 0, end = 0;
    Point lo = Point::Constant(std::numeric_limits<float>::infinity());
    Point hi = Point::Constant(-std::numeric_limits<float>::infinity());
    bool finite = true;  // a block with a non-finite coordinate is never skipped
    float max_d = std::numeric_limits<float>::infinity();
    std::size_t arg = 0;
  };
  std::vector<Block> blocks;
  PointCloud pts;
  std::vector<float> x, y, z;                 // pts by coordinate, for 4-wide distance updates
  std::vector<std::size_t> index, position;  // position[input index] = place in pts
};

// Cubic cells of about 256 points each on a surface-like cloud (side ~ 16 / sqrt(N) of the box's
// largest side); non-finite points share one block.
Blocks makeBlocks(const PointCloud& in) {
  Point lo = Point::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  for (const auto& p : in)
    if (p.allFinite()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const float extent = (hi - lo).maxCoeff();
  const float side = extent > 0.f ? extent * 16.f / std::sqrt(static_cast<float>(in.size())) : 1.f;
  std::unordered_map<std::uint64_t, std::size_t> cell_to_block;
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Point& p = in[i];
    std::uint64_t key = ~0ULL;  // the non-finite points' block
    if (p.allFinite()) {
      const Eigen::Vector3f q = ((p - lo) / side).array().floor();
      key = (static_cast<std::uint64_t>(q.x()) << 42) | (static_cast<std::uint64_t>(q.y()) << 21) |
            static_cast<std::uint64_t>(q.z());
    }
    const auto it = cell_to_block.emplace(key, members.size());
    if (it.second) members.emplace_back();
    members[it.first->second].push_back(i);
  }
  Blocks out;
  out.blocks.resize(members.size());
  out.pts.reserve(in.size());
  out.index.reserve(in.size());
  out.position.resize(in.size());
  for (std::size_t b = 0; b < members.size(); ++b) {
    auto& blk = out.blocks[b];
    blk.begin = blk.arg = out.pts.size();
    for (std::size_t i : members[b]) {
      const Point& p = in[i];
      out.position[i] = out.pts.size();
      out.pts.push_back(p);
      out.x.push_back(p.x()), out.y.push_back(p.y()), out.z.push_back(p.z());
      out.index.push_back(i);
      if (p.allFinite()) blk.lo = blk.lo.cwiseMin(p), blk.hi = blk.hi.cwiseMax(p);
      else blk.finite = false;
    }
    blk.end = out.pts.size();
  }
  return out;
}

// True when no member of `b` can come nearer to `c` than b.max_d: the squared distance from c to
// the box, with a margin for rounding, is at least the block's largest current distance.
bool unchanged(const Blocks::Block& b, const Point& c) {
  if (!b.finite || !c.allFinite()) return false;
  const Point e = (b.lo - c).cwiseMax(c - b.hi).cwiseMax(Point::Zero());
  return e.squaredNorm() * (1.f - 1e-5f) >= b.max_d;
}

// Lowers dist[i] to the squared distance from point i to c over [begin, end) and returns the
// largest dist there. The squared norm is summed as Eigen's squaredNorm does, x^2 + (y^2 + z^2),
// so the distances are those of the plain loop to the bit. A chosen point's -1 stays (distances
// are >= 0), and so does a NaN comparison's old value.
float shrinkDistances(const Blocks& g, std::size_t begin, std::size_t end, const Point& c, float* dist) {
  const float *x = g.x.data(), *y = g.y.data(), *z = g.z.data();
  float m = -std::numeric_limits<float>::infinity();
  std::size_t i = begin;
#ifdef __SSE2__
  const __m128 cx = _mm_set1_ps(c.x()), cy = _mm_set1_ps(c.y()), cz = _mm_set1_ps(c.z());
  __m128 vm = _mm_set1_ps(m);
  for (; i + 4 <= end; i += 4) {
    const __m128 dx = _mm_sub_ps(_mm_loadu_ps(x + i), cx), dy = _mm_sub_ps(_mm_loadu_ps(y + i), cy),
                 dz = _mm_sub_ps(_mm_loadu_ps(z + i), cz);
    const __m128 di = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_add_ps(_mm_mul_ps(dy, dy), _mm_mul_ps(dz, dz)));
    __m128 d = _mm_loadu_ps(dist + i);
    const __m128 lower = _mm_cmplt_ps(di, d);
    d = _mm_or_ps(_mm_and_ps(lower, di), _mm_andnot_ps(lower, d));
    _mm_storeu_ps(dist + i, d);
    vm = _mm_max_ps(vm, d);
  }
  alignas(16) float lanes[4];
  _mm_store_ps(lanes, vm);
  for (float l : lanes) m = l > m ? l : m;
#endif
  for (; i < end; ++i) {
    const float dx = x[i] - c.x(), dy = y[i] - c.y(), dz = z[i] - c.z();
    const float di = dx * dx + (dy * dy + dz * dz);
    if (di < dist[i]) dist[i] = di;
    if (dist[i] > m) m = dist[i];
  }
  return m;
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

  // Exactly the plain O(n N) loop (each step: every point's distance to the chosen set shrinks to
  // its distance to the new point, then the farthest point, lowest index on ties, is next), but
  // over spatial blocks: a block whose box is no nearer the new point than its farthest point's
  // current distance cannot change, so it is skipped and keeps its farthest point. Late in the
  // sampling almost every block is skipped (the data generator spent half its time here).
  Blocks g = makeBlocks(in);
  std::vector<float> dist(N, std::numeric_limits<float>::infinity());  // by position in g.pts

  PointCloud out;
  out.reserve(n);
  std::size_t current = g.position[drawIndex(rng, N)];
  for (int k = 0; k < n; ++k) {
    const Point c = g.pts[current];
    out.push_back(c);
    dist[current] = -1.f;  // chosen: never picked again
    std::size_t best = 0;
    float best_d = -std::numeric_limits<float>::infinity();
    for (auto& blk : g.blocks) {
      const bool holds_current = current >= blk.begin && current < blk.end;
      if (holds_current || !unchanged(blk, c)) {
        blk.max_d = shrinkDistances(g, blk.begin, blk.end, c, dist.data());
        blk.arg = blk.begin;  // members ascend: the first at the largest distance has the lowest index
        while (dist[blk.arg] != blk.max_d) ++blk.arg;
      }
      if (blk.max_d > best_d || (blk.max_d == best_d && g.index[blk.arg] < g.index[best]))
        best_d = blk.max_d, best = blk.arg;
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
