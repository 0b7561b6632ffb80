#pragma once
// Fixed-size resampling of point clouds for the completion network (its input is always
// exactly n points). Both functions are deterministic for a seed and always return n points.
#include <cstdint>

#include "mapnbv/common/types.h"

namespace mapnbv {

// Farthest point sampling over the points in lexicographic order (so the subset depends on the
// point set, not on its order): starts at an index chosen by `seed`, then repeatedly adds the
// point farthest from the points chosen so far (ties: lowest index). The result is that of the plain O(n * N) loop; spatial blocks that
// cannot change are skipped, so it runs in a fraction of that time.
// If in.size() >= n the result is n distinct input points (distinct indices). If in.size() < n
// the result is every input point once (in input order) followed by n - in.size() repeats drawn
// uniformly with `seed`. Throws InputError naming "point cloud" on empty input or n <= 0.
PointCloud farthestPointSample(const PointCloud& in, int n, std::uint64_t seed);

// Uniform random subset of n distinct points (partial Fisher-Yates with `seed`); with the same
// padding rule and errors as farthestPointSample when in.size() < n.
PointCloud randomSubset(const PointCloud& in, int n, std::uint64_t seed);

}  // namespace mapnbv
