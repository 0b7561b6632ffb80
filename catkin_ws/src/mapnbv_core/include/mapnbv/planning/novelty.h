#pragma once
// Stopping rule (paper Algorithm 1, line 12): novelty = |S_{t-1}| / |S_t|, with S the fused object
// cloud; a robot stops once novelty > tau (tau = 0.95: the last step added under ~5% new points)
// or after a maximum number of iterations. What the prediction says is left enters through the
// decisions: with planner.min_gain_ratio, a robot whose best view would see too little new
// surface holds, adds nothing, and the novelty of its subgraph's cloud then stops it
// (nbv_planner.h).
#include <cstddef>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"

namespace mapnbv {

// Largest side of the axis-aligned box round `cloud` (0 for fewer than two points).
inline double largestExtent(const PointCloud& cloud) {
  return cloud.size() < 2 ? 0.0 : boundingBox(cloud).sizes().maxCoeff();
}

struct StoppingRule {
  double tau = 0.95;
  int max_iterations = 20;
  // A view of an object much larger than the camera's reach sees a small share of it, so a round
  // adds a few percent of the cloud while most of the object is unseen (a 150 m hull, a 25 m
  // camera: tau 0.95 stopped robots after one round at 0.15 coverage). true: the share a round
  // must add shrinks with what a view can see, tau' = 1 - (1 - tau) * share, share = min(1,
  // (camera range / the observed cloud's largest extent)^2). Where the camera reaches across the
  // object (80 m round a 20 m object) share = 1 and tau' = tau.
  bool tau_follows_view_share = false;
  double camera_range = 0.0;  // no YAML key: the caller sets the robots' camera's maximum range

  double novelty(std::size_t points_before, std::size_t points_now) const {
    if (points_now == 0) return 0.0;  // nothing seen yet: keep going
    return static_cast<double>(points_before) / static_cast<double>(points_now);
  }
  // The share of an object of this extent one view can see (1 when off or unknown).
  double viewShare(double object_extent) const {
    if (!tau_follows_view_share || !(camera_range > 0.0) || !(object_extent > camera_range)) return 1.0;
    const double r = camera_range / object_extent;
    return r * r;
  }
  double effectiveTau(double object_extent) const { return 1.0 - (1.0 - tau) * viewShare(object_extent); }
  // object_extent: largestExtent() of the cloud the novelty is of (used with tau_follows_view_share).
  bool shouldStop(std::size_t points_before, std::size_t points_now, int iteration, double object_extent = 0.0) const {
    return iteration >= max_iterations || novelty(points_before, points_now) > effectiveTau(object_extent);
  }

  // Keys tau, tau_follows_view_share and max_iterations of planner.yaml's top level (the batch
  // runner and the ROS planner read them alike); the caller rejects unknown keys.
  void read(ConfigReader& r) {
    r.get("tau", &tau);
    r.get("tau_follows_view_share", &tau_follows_view_share);
    r.get("max_iterations", &max_iterations);
    r.checkRange("tau", tau, 0.0, 1.0);
    r.checkRange("max_iterations", max_iterations, 1, 100000);
  }
};

}  // namespace mapnbv
