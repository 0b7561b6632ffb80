#pragma once
// Stopping rule (paper Algorithm 1, line 12): novelty = |S_{t-1}| / |S_t|, with S the fused object
// cloud; a robot stops once novelty > tau (tau = 0.95: the last step added under ~5% new points)
// or after a maximum number of iterations. What the prediction says is left enters through the
// decisions: with planner.min_gain_ratio, a robot whose best view would see too little new
// surface holds, adds nothing, and the novelty of its subgraph's cloud then stops it
// (nbv_planner.h).
#include <cstddef>

#include "mapnbv/common/config_reader.h"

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

  // Keys tau and max_iterations of planner.yaml's top level (the batch runner and the ROS
  // planner read them alike); the caller rejects unknown keys.
  void read(ConfigReader& r) {
    r.get("tau", &tau);
    r.get("max_iterations", &max_iterations);
    r.checkRange("tau", tau, 0.0, 1.0);
    r.checkRange("max_iterations", max_iterations, 1, 100000);
  }
};

}  // namespace mapnbv
