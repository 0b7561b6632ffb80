#pragma once
// Pieces shared by the team strategies (internal to src/planning/strategies).
#include <chrono>
#include <optional>

#include "mapnbv/planning/team_strategy.h"

namespace mapnbv {
namespace strategies {

inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The box of the views and the robots' positions: the path planner's bounds must hold them.
Eigen::AlignedBox3d viewsBox(const std::vector<CandidateView>& views, const std::vector<RobotInput>& robots);

// Control effort of one view as NbvPlanner measures it: an RRT-Connect path through the robot's
// OctoMap (distance: path) or the straight line (distance: euclidean). nullopt: unreachable.
class Reachability {
 public:
  Reachability(const NbvPlannerConfig& config, const SceneOccupancy& occupancy, const Eigen::AlignedBox3d& object_box,
               const Eigen::AlignedBox3d& must_reach = Eigen::AlignedBox3d());
  std::optional<PlannedPath> plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const;
  int queries() const { return queries_; }

 private:
  bool use_paths_;
  std::unique_ptr<PathPlanner> planner_;
  mutable int queries_ = 0;
};

// Fills a plan for a reachable chosen view.
void setChosen(RobotPlan* plan, const CandidateView& view, int index, const PlannedPath& path);

// Plans to plan->candidates in the order of `preference` (indices), skipping those `skip`
// rejects, marks each tried one feasible or not, and takes the first reachable one
// (setChosen). Returns its index, or -1 when none is reachable (the plan is left as it was).
template <typename Skip>
int chooseFirstReachable(RobotPlan* plan, const std::vector<int>& preference, const Reachability& reach,
                         const Eigen::Vector3d& start, Skip skip) {
  for (int k : preference) {
    const CandidateView& view = plan->candidates[k].view;
    if (skip(view)) continue;
    const auto path = reach.plan(start, view.position);
    plan->candidates[k].feasible = path ? 1 : 0;
    if (!path) continue;
    setChosen(plan, view, k, *path);
    return k;
  }
  return -1;
}

}  // namespace strategies
}  // namespace mapnbv
