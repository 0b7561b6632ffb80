#include "mapnbv/planning/team_strategy.h"

#include "mapnbv/common/registry.h"
#include "strategy_common.h"

namespace mapnbv {

void TeamStrategyConfig::readStrategyKeys(ConfigReader& r) {
  r.require("type", &type);
  r.get("assignment_time_budget", &assignment_time_budget);
  ConfigReader f = r.child("frontier");
  frontier = FrontierConfig::fromConfig(f);
  f.rejectUnknownKeys();
  if (r.has("view_space")) {  // replaces the planner's candidate view space for this strategy
    ConfigReader v = r.child("view_space");
    planner.candidates = CandidateViewConfig::fromConfig(v);
    v.rejectUnknownKeys();
  }
  if (r.has("visibility")) {  // replaces the planner's visibility method for this strategy
    ConfigReader v = r.child("visibility");
    planner.visibility = VisibilityConfig::fromConfig(v);
    planner.visibility.point_spacing = planner.voxel_size;  // as the planner's own (NbvPlannerConfig)
    v.rejectUnknownKeys();
  }
  // The planner's worth-a-flight, fallback and continuation keys, for experiments that compare them
  // (nbv_planner.h).
  planner.readWorthAndFallbackKeys(r);
  const auto known = TeamStrategy::types();
  r.checkOneOf("type", type, known);
}

std::unique_ptr<TeamStrategy> TeamStrategy::create(const TeamStrategyConfig& config) {
  return Registry<TeamStrategy>::create(config.type, config, "strategy.type");
}

std::vector<std::string> TeamStrategy::types() { return Registry<TeamStrategy>::types(); }

std::vector<CandidateSummary> summarize(const std::vector<CandidateEvaluation>& candidates) {
  std::vector<CandidateSummary> out;
  out.reserve(candidates.size());
  for (const auto& c : candidates) out.push_back({c.view, c.gain, c.planned ? (c.feasible ? 1 : 0) : -1});
  return out;
}

RobotPlan planFromDecision(int robot, const NbvDecision& d) {
  RobotPlan p;
  p.candidates = summarize(d.candidates);
  p.robot = robot;
  p.status = d.status;
  p.max_gain = d.max_gain;
  p.planning_ms = d.planning_ms;
  p.fallback = d.fallback;
  if (d.view_space_switched) p.view_space = d.view_space;
  if (d.status == NbvDecision::Status::kChosen) {
    const CandidateEvaluation& e = d.chosen();
    p.view = e.view;
    p.path = e.path;
    p.view_index = d.index;
    p.gain = e.gain;
  }
  return p;
}

RobotPlan holdingPlan(int robot) {
  RobotPlan p;
  p.robot = robot;
  p.status = NbvDecision::Status::kNoGain;
  return p;
}

namespace strategies {

Eigen::AlignedBox3d viewsBox(const std::vector<CandidateView>& views, const std::vector<RobotInput>& robots) {
  Eigen::AlignedBox3d box;
  for (const auto& v : views) box.extend(v.position);
  for (const auto& r : robots) box.extend(r.pose.translation());
  return box;
}

Reachability::Reachability(const NbvPlannerConfig& config, const SceneOccupancy& occupancy,
                           const Eigen::AlignedBox3d& object_box, const Eigen::AlignedBox3d& must_reach)
    : use_paths_(config.distance == "path") {
  if (use_paths_) planner_ = std::make_unique<PathPlanner>(occupancy, object_box, config.path, must_reach);
}

std::optional<PlannedPath> Reachability::plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const {
  ++queries_;
  if (use_paths_) return planner_->plan(start, goal);
  PlannedPath p;
  p.waypoints = {start, goal};
  p.length = (goal - start).norm();
  return p;
}

void setChosen(RobotPlan* plan, const CandidateView& view, int index, const PlannedPath& path) {
  plan->status = NbvDecision::Status::kChosen;
  plan->view = view;
  plan->view_index = index;
  plan->path = path;
}

}  // namespace strategies
}  // namespace mapnbv
