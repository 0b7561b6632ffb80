// CO(c)-CP(c)-Optimal (paper Section V-C): a central server fuses every observation, predicts
// once, and assigns robots to candidate views so that the joint gain (predicted voxels seen by
// the union of the chosen views) is maximal; among optimal assignments, the one with the
// smallest maximum displacement. Exact by branch and bound (planning/view_assignment.h).
// Displacements are straight lines (a lower bound on the path); an assigned view that turns out
// unreachable for its robot is excluded for that robot and the assignment solved again.
#include <chrono>
#include <cmath>
#include <limits>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/registry.h"
#include "mapnbv/planning/view_assignment.h"
#include "strategy_common.h"

namespace mapnbv {
namespace {

class CentralizedOptimalStrategy : public TeamStrategy {
 public:
  explicit CentralizedOptimalStrategy(const TeamStrategyConfig& c)
      : TeamStrategy(c), planner_(c.planner), predictor_(Predictor::create(c.predictor)) {}

  ObservationSharing sharing() const override { return ObservationSharing::kCentral; }

  TeamRoundResult decideRound(const TeamRoundInput& in) override {
    TeamRoundResult out;
    if (in.robots.empty()) return out;
    // Central fusion: every robot holds the same fused cloud, the server's.
    const ObservationFusion& fusion = *in.robots.front().fusion;
    const PointCloud observed = fusion.objectCloud().points();
    if (observed.empty()) {  // nobody has seen the object yet
      for (const RobotInput& r : in.robots) out.plans.push_back(holdingPlan(r.id));
      return out;
    }
    const auto prediction = std::make_shared<const PointCloud>(predictor_->predict(observed));
    const auto t_assign = std::chrono::steady_clock::now();
    // Views and gains on the same continued prediction as the sequential planners'.
    PointCloud predicted = *prediction;
    const PointCloud past = planner_.continuation(observed, predicted, &fusion.occupancy());
    predicted.insert(predicted.end(), past.begin(), past.end());
    const std::vector<CandidateView> views = generateCandidateViews(predicted, config_.planner.candidates, &fusion.occupancy());
    const std::vector<CandidateEvaluation> gains = planner_.evaluateGains(views, observed, predicted, {}, &fusion.occupancy());

    ViewAssignmentProblem problem;
    problem.candidate_voxels = candidateVoxelSets(gains);
    std::size_t max_gain = 0;
    for (const auto& e : gains) max_gain = std::max(max_gain, e.gain);
    for (const RobotInput& r : in.robots) {
      std::vector<double> row;
      for (const auto& v : views) row.push_back((v.position - r.pose.translation()).norm());
      problem.cost.push_back(std::move(row));
    }

    strategies::Reachability reach(config_.planner, fusion.occupancy(), boundingBox(predicted),
                                   strategies::viewsBox(views, in.robots));
    std::vector<std::optional<PlannedPath>> paths(in.robots.size());
    ViewAssignment a;
    const double inf = std::numeric_limits<double>::infinity();
    while (true) {
      a = solveOptimalAssignment(problem, config_.assignment_time_budget);
      out.optimal = out.optimal && a.optimal;
      bool replan = false;
      for (size_t i = 0; i < in.robots.size(); ++i) {
        const int k = a.candidate_of_robot[i];
        paths[i].reset();
        if (k < 0 || gains[k].gain == 0) continue;  // nothing to see there: hold
        paths[i] = reach.plan(in.robots[i].pose.translation(), views[k].position);
        if (!paths[i]) {
          problem.cost[i][k] = inf;  // unreachable for this robot: solve again without it
          replan = true;
        }
      }
      if (!replan) break;
    }
    out.decision_ms = strategies::msSince(t_assign);
    for (size_t i = 0; i < in.robots.size(); ++i) {
      RobotPlan p;
      p.robot = in.robots[i].id;
      p.max_gain = max_gain;
      p.prediction = prediction;
      for (size_t c = 0; c < views.size(); ++c)  // unreachable: found so for this robot; the assigned: reached
        p.candidates.push_back({views[c], gains[c].gain,
                                std::isinf(problem.cost[i][c]) ? 0 : (static_cast<int>(c) == a.candidate_of_robot[i] && paths[i] ? 1 : -1)});
      const int k = a.candidate_of_robot[i];
      if (paths[i]) {
        strategies::setChosen(&p, views[k], k, *paths[i]);
        p.gain = gains[k].gain;
      } else {
        p.status = max_gain == 0 ? NbvDecision::Status::kNoGain : NbvDecision::Status::kNoFeasibleCandidate;
        if (k >= 0 && gains[k].gain == 0) p.status = NbvDecision::Status::kNoGain;
      }
      p.planning_ms = out.decision_ms;  // every robot waits for the server's answer
      out.plans.push_back(std::move(p));
    }
    return out;
  }

 private:
  NbvPlanner planner_;
  std::unique_ptr<Predictor> predictor_;
};

}  // namespace

MAPNBV_REGISTER(TeamStrategy, CentralizedOptimalStrategy, "centralized_optimal");

}  // namespace mapnbv
