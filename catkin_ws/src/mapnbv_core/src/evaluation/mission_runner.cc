#include "mapnbv/evaluation/mission_runner.h"

#include <algorithm>

#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/communication_graph.h"

namespace mapnbv {

namespace {
FusionConfig withObjectSize(FusionConfig f, double size) {
  if (!(f.object_size > 0.0)) f.object_size = size;
  return f;
}
}  // namespace

MissionRunner::MissionRunner(const MissionConfig& config)
    : config_(config), sim_(config.sim), camera_(CameraModel::fromConfig(config.sim.camera)) {
  const FusionConfig fc = withObjectSize(config.fusion, sim_.scene().targetSize());
  for (int i = 0; i < sim_.numRobots(); ++i) fusion_.emplace_back(fc);
  voxel_size_ = fc.effectiveVoxelSize();
  predictor_ = Predictor::create(config.predictor);
  NbvPlannerConfig pc = config.planner;
  pc.voxel_size = voxel_size_;
  pc.visibility.point_spacing = voxel_size_;
  pc.camera = config.sim.camera;
  pc.camera_pitch = config.sim.camera_pitch;
  planner_ = std::make_unique<NbvPlanner>(pc);
}

void MissionRunner::captureAndShare(const std::vector<int>& robots) {
  std::vector<Eigen::Vector3d> positions;
  for (int i = 0; i < sim_.numRobots(); ++i) positions.push_back(sim_.robot(i).pose.translation());
  const auto groups = communicationSubgraphs(positions, config_.comm_range);
  for (int id : robots) {
    const Capture c = sim_.capture(id);
    const SegmentedFrame f = segmentDepth(camera_, c.depth, &c.labels, c.T_world_camera, config_.segmentation);
    Observation obs;
    obs.robot_id = id;
    obs.sequence = c.sequence;
    obs.stamp = c.stamp;
    obs.sensor_origin = f.sensor_origin;
    obs.object_points = f.object_points;
    obs.scene_points = f.scene_points;
    obs.free_ray_ends = f.free_rays_end;
    for (const auto& g : groups)
      if (std::find(g.begin(), g.end(), id) != g.end())
        for (int member : g) fusion_[member].integrate(obs);
  }
}

PointCloud MissionRunner::teamCloud() const {
  VoxelCloud team(voxel_size_);
  for (const auto& f : fusion_) team.insert(f.objectCloud().points());
  return team.points();
}

ReconstructionMetrics MissionRunner::scoreTeam() const {
  const PointCloud team = teamCloud();
  const double size = sim_.scene().targetSize();
  return evaluateReconstruction(sim_.scene().groundTruth(), team, team.size(), size,
                                config_.coverage_threshold_ratio * size);
}

std::vector<RoundRecord> MissionRunner::run(const std::function<void(const RoundRecord&)>& progress) {
  std::vector<RoundRecord> records;
  const int n = sim_.numRobots();
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  captureAndShare(all);
  std::vector<bool> stopped(n, false);
  std::vector<std::size_t> points_before(n, 0);
  for (int round = 0; std::count(stopped.begin(), stopped.end(), false) > 0; ++round) {
    std::vector<Eigen::Vector3d> positions;
    for (int i = 0; i < n; ++i) positions.push_back(sim_.robot(i).pose.translation());
    const auto groups = communicationSubgraphs(positions, config_.comm_range);
    std::vector<int> moving;
    for (const auto& g : groups) {
      std::vector<Claim> claims;  // of the lower IDs of this subgraph, this round
      for (int id : g) {          // ascending ids: sequential greedy assignment
        if (stopped[id]) continue;
        RoundRecord rec;
        rec.robot = id;
        rec.round = round;
        rec.subgraph_size = static_cast<int>(g.size());
        const std::size_t now = fusion_[id].pointsSeen();
        rec.robot_points = now;
        if (round > 0 && config_.stopping.shouldStop(points_before[id], now, round)) {
          stopped[id] = true;
          rec.status = "stopped";
        } else {
          points_before[id] = now;
          const PointCloud observed = fusion_[id].objectCloud().points();
          const PointCloud predicted = predictor_->predict(observed);
          const NbvDecision d = planner_->decide(sim_.robot(id).pose, observed, predicted, &fusion_[id].occupancy(), claims);
          rec.planning_ms = d.planning_ms;
          rec.max_gain = d.max_gain;
          if (d.status == NbvDecision::Status::kChosen) {
            const CandidateEvaluation& e = d.chosen();
            rec.status = "chosen";
            rec.gain = e.gain;
            rec.view_index = d.index;
            rec.view = e.view.position;
            Claim c;
            c.robot_id = id;
            c.round = round;
            c.view = e.view;
            c.voxels = e.new_voxels;
            claims.push_back(std::move(c));
            std::vector<Waypoint> path;
            const auto& w = e.path.waypoints;
            // As the planner nodelet: face along the flight, the view's yaw at the end.
            for (size_t k = 1; k < w.size(); ++k)
              path.push_back(Waypoint{w[k], k + 1 == w.size() ? e.view.yaw : yawFacing(w[k - 1], w[k])});
            if (path.empty()) path.push_back({e.view.position, e.view.yaw});
            sim_.followPath(id, path);
          } else {
            rec.status = d.status == NbvDecision::Status::kNoGain ? "no_gain" : "no_feasible_candidate";
          }
          moving.push_back(id);  // every active robot captures this round (holding: in place)
        }
        rec.distance_flown = sim_.robot(id).distance_flown;
        records.push_back(rec);
      }
    }
    // Fly until everyone has arrived, then the round's captures.
    bool any = false;
    for (int id : moving) any = any || sim_.robot(id).moving;
    for (int steps = 0; any && steps < 1000000; ++steps) {
      sim_.step();
      any = false;
      for (int id : moving) any = any || sim_.robot(id).moving;
    }
    if (!moving.empty()) captureAndShare(moving);
    const ReconstructionMetrics team = scoreTeam();
    for (auto& r : records)
      if (r.round == round) {
        r.team = team;
        r.distance_flown = sim_.robot(r.robot).distance_flown;
        if (progress) progress(r);
      }
  }
  return records;
}

}  // namespace mapnbv
