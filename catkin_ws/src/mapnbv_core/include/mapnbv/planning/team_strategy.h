#pragma once
// Team strategies: how a team shares observations and picks next views, one class per strategy,
// chosen by `type:` from a registry (common/registry.h). The paper's names (Section V):
//   map_nbv              CO(d)-CP(d)-Greedy: observations shared inside communication subgraphs,
//                        each robot predicts on its fused cloud and decides in ID order with the
//                        lower IDs' claims (the MAP-NBV planner, Algorithm 1)
//   io_ip                IO-IP: no shared observations, no claims (naive multi-robot Pred-NBV)
//   centralized_greedy   CO(c)-CP(c)-Greedy: central fusion and prediction, sequential greedy
//   centralized_optimal  CO(c)-CP(c)-Optimal: central fusion and prediction, the assignment of
//                        robots to candidates with the largest joint gain (branch and bound),
//                        ties broken by the smallest maximum displacement
//   frontier             multi-agent frontier baseline (Aleotti et al. 2014 as modified in the
//                        paper): view sphere around the observed centre, scored by unknown voxels
//                        seen, later robots keep d_min from the poses chosen this round
//   oracle               map_nbv with the ground truth as the prediction (upper bound; evaluation)
//   random               a random reachable candidate view (lower bound)
// All strategies use the same stopping rule (novelty.h), applied by the caller per robot.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/completion/predictor.h"
#include "mapnbv/mapping/observation_fusion.h"
#include "mapnbv/planning/frontier.h"
#include "mapnbv/planning/nbv_planner.h"

namespace mapnbv {

// Who receives a robot's observations (the CO/IO part of the paper's naming).
enum class ObservationSharing {
  kSubgraph,  // CO(d): the members of its communication subgraph
  kNone,      // IO: nobody
  kCentral,   // CO(c): a central server that serves everyone, whatever the range
};

struct TeamStrategyConfig {
  std::string type = "map_nbv";
  NbvPlannerConfig planner;  // candidates, visibility, paths, lambda (shared by all strategies)
  PredictorConfig predictor;
  FrontierConfig frontier;
  double assignment_time_budget = 60.0;  // s per centralized optimal assignment; <= 0: no limit
  std::uint64_t seed = 1;                // random strategy

  // Strategy-specific keys: type, assignment_time_budget, frontier (sub-map), view_space (a
  // candidates sub-map replacing the planner's: candidate_views.h), visibility (a sub-map
  // replacing the planner's: visibility.h) and the planner's worth, fallback and continuation
  // keys (NbvPlannerConfig::readWorthAndFallbackKeys, replacing the planner's). The
  // planner and predictor come from their own YAML files (read them first); the caller rejects
  // unknown keys.
  void readStrategyKeys(ConfigReader& reader);
};

// One robot of the group that decides together this round.
struct RobotInput {
  int id = 0;
  Transform pose = Transform::Identity();
  const ObservationFusion* fusion = nullptr;  // what this robot knows (own + shared captures)
};

struct TeamRoundInput {
  int round = 0;
  std::vector<RobotInput> robots;             // active robots of the group, ascending id
  const PointCloud* ground_truth = nullptr;   // evaluation only (the oracle)
};

// A candidate view as scored this round (for traces and visualisation).
struct CandidateSummary {
  CandidateView view;
  std::size_t gain = 0;
  int feasible = -1;  // 1 reachable, 0 unreachable, -1 not planned
};

// What one robot does this round.
struct RobotPlan {
  int robot = 0;
  NbvDecision::Status status = NbvDecision::Status::kNoGain;
  CandidateView view;      // chosen view (valid when status == kChosen)
  PlannedPath path;        // from the current position to the view
  int view_index = -1;     // into this round's candidate set
  std::size_t gain = 0, max_gain = 0;
  std::size_t claimed_voxels = 0;  // voxels broadcast in the claim (0: nothing broadcast)
  double planning_ms = 0.0;        // this robot's own decision time
  std::vector<CandidateSummary> candidates;           // what it scored (may be empty)
  std::shared_ptr<const PointCloud> prediction;       // what it planned on (null: none)
  std::string fallback;                               // non-empty: decided on the fallback prediction, and why
  std::string view_space;                             // non-empty: the views were another view space's (NbvDecision)
  bool chosen() const { return status == NbvDecision::Status::kChosen; }
};

struct TeamRoundResult {
  std::vector<RobotPlan> plans;  // one per input robot, same order
  double decision_ms = 0.0;      // the group's decision time (sequential greedy: the slowest robot's
                                 // NbvPlanner::prepare plus every robot's select in ID order)
  bool optimal = true;           // false when a time budget cut an exact assignment
};

class TeamStrategy {
 public:
  using Config = TeamStrategyConfig;
  explicit TeamStrategy(const TeamStrategyConfig& config) : config_(config) {
    config_.planner.candidates.forCamera(config_.planner.camera);  // the views keep within its range
  }
  virtual ~TeamStrategy() = default;

  virtual ObservationSharing sharing() const = 0;
  // Decides the views of one group: a communication subgraph (kSubgraph), a single robot (kNone)
  // or every active robot (kCentral). Throws InputError on an empty observation.
  virtual TeamRoundResult decideRound(const TeamRoundInput& input) = 0;
  const TeamStrategyConfig& config() const { return config_; }

  static std::unique_ptr<TeamStrategy> create(const TeamStrategyConfig& config);
  static std::vector<std::string> types();

 protected:
  TeamStrategyConfig config_;
};

// Converts a planner decision into a robot plan (shared by the strategies built on NbvPlanner).
RobotPlan planFromDecision(int robot, const NbvDecision& d);
// A robot that has seen nothing of the object yet (its camera's range falls short of it, its
// subgraph has no observation): no view to plan from, so it holds its position and captures
// again, as the ROS planner does (status no_gain); the mission goes on with the others.
RobotPlan holdingPlan(int robot);
// The candidates of a decision as summaries.
std::vector<CandidateSummary> summarize(const std::vector<CandidateEvaluation>& candidates);

}  // namespace mapnbv
