#pragma once
// Stopping rule (paper Algorithm 1, line 12): novelty = |S_{t-1}| / |S_t|, with S the fused object
// cloud; a robot stops once novelty > tau (tau = 0.95: the last step added under ~5% new points)
// or after a maximum number of iterations.
#include <cstddef>

namespace mapnbv {

struct StoppingRule {
  double tau = 0.95;
  int max_iterations = 20;

  double novelty(std::size_t points_before, std::size_t points_now) const {
    if (points_now == 0) return 0.0;  // nothing seen yet: keep going
    return static_cast<double>(points_before) / static_cast<double>(points_now);
  }
  bool shouldStop(std::size_t points_before, std::size_t points_now, int iteration) const {
    return iteration >= max_iterations || novelty(points_before, points_now) > tau;
  }
};

}  // namespace mapnbv
