// Random views (lower bound): each robot flies to a random reachable view of the paper's
// candidate rings around what it has observed (no prediction, no gain), avoiding the views
// lower IDs took this round. Seeded: the same mission seed gives the same views.
#include <algorithm>
#include <chrono>
#include <numeric>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/registry.h"
#include "strategy_common.h"

namespace mapnbv {
namespace {

class RandomViewStrategy : public TeamStrategy {
 public:
  explicit RandomViewStrategy(const TeamStrategyConfig& c) : TeamStrategy(c), rng_(c.seed * 7919 + 17) {}

  ObservationSharing sharing() const override { return ObservationSharing::kSubgraph; }

  TeamRoundResult decideRound(const TeamRoundInput& in) override {
    TeamRoundResult out;
    std::vector<Eigen::Vector3d> taken;
    for (const RobotInput& r : in.robots) {
      const auto t0 = std::chrono::steady_clock::now();
      const PointCloud observed = r.fusion->objectCloud().points();
      if (observed.empty()) {
        out.plans.push_back(holdingPlan(r.id));
        continue;
      }
      const std::vector<CandidateView> views = generateCandidateViews(observed, config_.planner.candidates, &r.fusion->occupancy());
      std::vector<int> order(views.size());
      std::iota(order.begin(), order.end(), 0);
      std::shuffle(order.begin(), order.end(), rng_);
      RobotPlan p;
      p.robot = r.id;
      p.status = NbvDecision::Status::kNoFeasibleCandidate;
      for (const auto& v : views) p.candidates.push_back({v, 0, -1});
      strategies::Reachability reach(config_.planner, r.fusion->occupancy(), boundingBox(observed),
                                     strategies::viewsBox(views, {r}));
      const int k = strategies::chooseFirstReachable(&p, order, reach, r.pose.translation(), [&](const CandidateView& v) {
        return std::any_of(taken.begin(), taken.end(), [&](const Eigen::Vector3d& t) { return (t - v.position).norm() < 1e-6; });
      });
      if (k >= 0) taken.push_back(views[k].position);
      p.planning_ms = strategies::msSince(t0);
      out.decision_ms += p.planning_ms;
      out.plans.push_back(std::move(p));
    }
    return out;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace

MAPNBV_REGISTER(TeamStrategy, RandomViewStrategy, "random");

}  // namespace mapnbv
