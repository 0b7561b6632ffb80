// Multi-agent frontier baseline (Aleotti et al. 2014, modified as in Pred-NBV / MAP-NBV): no
// prediction. Views on a sphere around the centre of the observed object face that centre and
// are scored by the unknown voxels near the object they would see; robots of a subgraph pick
// in ID order, each the best remaining reachable view at least d_min from the views chosen
// before it this round. Observations are shared inside subgraphs as for MAP-NBV.
#include <chrono>

#include <omp.h>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/registry.h"
#include "strategy_common.h"

namespace mapnbv {
namespace {

class FrontierStrategy : public TeamStrategy {
 public:
  explicit FrontierStrategy(const TeamStrategyConfig& c)
      : TeamStrategy(c), planner_(c.planner), camera_(CameraModel::fromConfig(c.planner.camera)) {}

  ObservationSharing sharing() const override { return ObservationSharing::kSubgraph; }

  TeamRoundResult decideRound(const TeamRoundInput& in) override {
    TeamRoundResult out;
    std::vector<Eigen::Vector3d> taken;  // views chosen this round by lower IDs
    for (const RobotInput& r : in.robots) {
      const auto t0 = std::chrono::steady_clock::now();
      const PointCloud observed = r.fusion->objectCloud().points();
      if (observed.empty()) {
        out.plans.push_back(holdingPlan(r.id));
        continue;
      }
      const SceneOccupancy& map = r.fusion->occupancy();
      const std::vector<CandidateView> views = frontierCandidateViews(observed, config_.frontier);
      const FrontierGeometry geometry = frontierGeometry(observed, config_.frontier);
      const Eigen::AlignedBox3d& region = geometry.region;
      const std::vector<Eigen::Vector3d> frontiers = extractFrontierVoxels(map, region);
      std::vector<FrontierScore> scores(views.size());
      const int n = static_cast<int>(views.size());
      const int threads = config_.planner.threads > 0 ? config_.planner.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
      for (int k = 0; k < n; ++k)
        scores[k] = scoreFrontierView(map, camera_, planner_.cameraPose(views[k]), region, frontiers,
                                      config_.frontier.ray_subsample);
      const std::vector<int> ranked = rankFrontierCandidates(views, scores, taken, geometry.min_separation);

      RobotPlan p;
      p.robot = r.id;
      for (const auto& s : scores) p.max_gain = std::max(p.max_gain, s.unknown_seen);
      p.status = ranked.empty() ? NbvDecision::Status::kNoGain : NbvDecision::Status::kNoFeasibleCandidate;
      for (size_t k = 0; k < views.size(); ++k) p.candidates.push_back({views[k], scores[k].unknown_seen, -1});
      strategies::Reachability reach(config_.planner, map, region, strategies::viewsBox(views, {r}));
      const int k = strategies::chooseFirstReachable(&p, ranked, reach, r.pose.translation(),
                                                     [](const CandidateView&) { return false; });  // ranked: d_min applied
      if (k >= 0) {
        p.gain = scores[k].unknown_seen;
        taken.push_back(views[k].position);
      }
      p.planning_ms = strategies::msSince(t0);
      out.decision_ms += p.planning_ms;
      out.plans.push_back(std::move(p));
    }
    return out;
  }

 private:
  NbvPlanner planner_;  // camera pose convention only
  CameraModel camera_;
};

}  // namespace

MAPNBV_REGISTER(TeamStrategy, FrontierStrategy, "frontier");

}  // namespace mapnbv
