// Strategies built on the MAP-NBV planner (NbvPlanner): each robot of a group, in ascending ID
// order, predicts the object from what it knows and takes the nearest view among those with
// gain >= lambda * max gain, not counting what the lower IDs claimed this round. They differ in
// who shares observations, where the prediction comes from, and whether claims are counted.
#include <algorithm>
#include <chrono>
#include <map>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/registry.h"
#include "strategy_common.h"

namespace mapnbv {
namespace {

class SequentialGreedyStrategy : public TeamStrategy {
 public:
  explicit SequentialGreedyStrategy(const TeamStrategyConfig& c) : SequentialGreedyStrategy(c, c.planner) {}
  SequentialGreedyStrategy(const TeamStrategyConfig& c, const NbvPlannerConfig& planner)
      : TeamStrategy(c), planner_(planner) {}

  // Each robot prepares its decision (prediction aside: candidate views and what each would
  // see) from its own state, as the ROS planners do in parallel on their own computers; then, in
  // ID order, each removes the lower IDs' claims and selects. The round's decision time is that
  // critical path: the slowest preparation plus the selections one after another.
  TeamRoundResult decideRound(const TeamRoundInput& in) override {
    TeamRoundResult out;
    std::vector<std::shared_ptr<const PointCloud>> predictions(in.robots.size());
    std::vector<PreparedDecision> prepared(in.robots.size());
    std::vector<char> seen_something(in.robots.size(), 0);
    std::shared_ptr<const PointCloud> shared_prediction;  // central server: one prediction
    double slowest_prepare = 0.0;
    for (std::size_t i = 0; i < in.robots.size(); ++i) {
      const RobotInput& r = in.robots[i];
      const PointCloud observed = r.fusion->objectCloud().points();
      if (observed.empty()) continue;  // holds (below); claims nothing
      seen_something[i] = 1;
      std::shared_ptr<const PointCloud> predicted = shared_prediction;
      if (!predicted) predicted = std::make_shared<const PointCloud>(prediction(observed, in));
      if (predictOncePerGroup()) shared_prediction = predicted;
      const bool claims_expected = i > 0;  // the lower IDs of the group claim before this robot selects
      prepared[i] = planner_.prepare(r.pose, observed, *predicted, &r.fusion->occupancy(), claims_expected,
                                     refuted(r.id, observed));
      predictions[i] = predicted;
      slowest_prepare = std::max(slowest_prepare, prepared[i].prepare_ms);
    }
    out.decision_ms = slowest_prepare;
    std::vector<Claim> claims;  // of the lower IDs of this group, this round
    for (std::size_t i = 0; i < in.robots.size(); ++i) {
      const RobotInput& r = in.robots[i];
      if (!seen_something[i]) {
        out.plans.push_back(holdingPlan(r.id));
        continue;
      }
      const NbvDecision d = planner_.decide(prepared[i], claims);
      RobotPlan p = planFromDecision(r.id, d);
      p.prediction = predictions[i];
      if (config_.planner.refute_unseen) looked_[r.id] = p.chosen() ? d.chosen().new_voxels : std::vector<VoxelKey>{};
      if (p.chosen() && in.robots.size() > 1) {
        const CandidateEvaluation& e = d.chosen();
        Claim c;
        c.robot_id = r.id;
        c.round = in.round;
        c.view = e.view;
        c.voxels = e.new_voxels;
        p.claimed_voxels = c.voxels.size();
        claims.push_back(std::move(c));
      }
      out.decision_ms += d.select_ms;
      out.plans.push_back(std::move(p));
    }
    return out;
  }

 protected:
  virtual PointCloud prediction(const PointCloud& observed, const TeamRoundInput&) const {
    if (!predictor_) predictor_ = Predictor::create(config_.predictor);  // lazily: the oracle needs none
    return predictor_->predict(observed);
  }
  virtual bool predictOncePerGroup() const { return false; }

  // refute_unseen: what the robot's last view was to see and its observation now lacks joins
  // what it refuted before (the ROS planner keeps the same per robot).
  std::shared_ptr<const VoxelKeySet> refuted(int robot, const PointCloud& observed) {
    if (!config_.planner.refute_unseen) return nullptr;
    auto& known = refuted_[robot];
    auto it = looked_.find(robot);
    if (it != looked_.end() && !it->second.empty()) {
      auto next = known ? std::make_shared<VoxelKeySet>(*known) : std::make_shared<VoxelKeySet>();
      const VoxelKeySet unseen = planner_.unseenAfterLooking(it->second, observed);
      next->insert(unseen.begin(), unseen.end());
      known = std::move(next);
      it->second.clear();
    }
    return known;
  }
  std::map<int, std::vector<VoxelKey>> looked_;                 // the last chosen view's new voxels
  std::map<int, std::shared_ptr<const VoxelKeySet>> refuted_;  // refuted by looking, per robot

  NbvPlanner planner_;
  mutable std::unique_ptr<Predictor> predictor_;
};

// CO(d)-CP(d)-Greedy: the MAP-NBV planner as the ROS nodes run it.
class MapNbvStrategy : public SequentialGreedyStrategy {
 public:
  using SequentialGreedyStrategy::SequentialGreedyStrategy;
  ObservationSharing sharing() const override { return ObservationSharing::kSubgraph; }
};

// IO-IP: every robot alone (groups of one), so neither observations nor claims are shared.
class IndependentStrategy : public SequentialGreedyStrategy {
 public:
  using SequentialGreedyStrategy::SequentialGreedyStrategy;
  ObservationSharing sharing() const override { return ObservationSharing::kNone; }
};

// CO(c)-CP(c)-Greedy: a server fuses everything, predicts once, assigns robots greedily by ID.
class CentralizedGreedyStrategy : public SequentialGreedyStrategy {
 public:
  using SequentialGreedyStrategy::SequentialGreedyStrategy;
  ObservationSharing sharing() const override { return ObservationSharing::kCentral; }

 protected:
  bool predictOncePerGroup() const override { return true; }
};

// MAP-NBV with a perfect prediction: the ground truth (evaluation only; an upper bound on what
// a better completion network could give).
class OracleStrategy : public SequentialGreedyStrategy {
 public:
  explicit OracleStrategy(const TeamStrategyConfig& c) : SequentialGreedyStrategy(c, wholeObject(c.planner)) {}
  ObservationSharing sharing() const override { return ObservationSharing::kSubgraph; }

 protected:
  PointCloud prediction(const PointCloud&, const TeamRoundInput& in) const override {
    if (!in.ground_truth || in.ground_truth->empty())
      throw InputError("oracle strategy", "needs the simulator's ground truth (evaluation only)");
    return *in.ground_truth;
  }
  bool predictOncePerGroup() const override { return true; }  // the same for every robot: one copy

 private:
  // The truth does not go on past anything: no cut-off continuation (planning/continuation.h).
  static NbvPlannerConfig wholeObject(NbvPlannerConfig c) {
    c.continuation_of_height = 0.0;
    return c;
  }
};

}  // namespace

MAPNBV_REGISTER(TeamStrategy, MapNbvStrategy, "map_nbv");
MAPNBV_REGISTER(TeamStrategy, IndependentStrategy, "io_ip");
MAPNBV_REGISTER(TeamStrategy, CentralizedGreedyStrategy, "centralized_greedy");
MAPNBV_REGISTER(TeamStrategy, OracleStrategy, "oracle");

}  // namespace mapnbv
