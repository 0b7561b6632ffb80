#include "mapnbv/evaluation/mission_runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/communication_graph.h"

namespace mapnbv {

namespace {
FusionConfig withObjectSize(FusionConfig f, double size) {
  if (!(f.object_size > 0.0)) f.object_size = size;
  return f;
}

// The node YAML files also hold ROS-only keys (frames, timeouts): read and ignore those.
void ignoreKeys(ConfigReader& r, std::initializer_list<const char*> keys) {
  for (const char* k : keys) {
    if (!r.has(k)) continue;
    std::string s;
    double d;
    try {
      r.get(k, &d);
    } catch (const InputError&) {
      r.get(k, &s);
    }
  }
}
}  // namespace

MissionConfig MissionConfig::fromConfigDir(const std::string& scene_yaml, const std::string& config_dir,
                                           const std::string& profile) {
  MissionConfig mc;
  const std::string profile_dir = config_dir + "/profiles/" + profile;
  if (!profile.empty() && !std::filesystem::is_directory(profile_dir))
    throw InputError("profile", "'" + profile + "' is not a profile (no folder " + profile_dir + ")");
  // The profile's version of a file, if it has one.
  auto overlay = [&](const std::string& name) {
    const std::string p = profile_dir + "/" + name;
    return !profile.empty() && std::filesystem::exists(p) ? p : std::string();
  };
  mc.sim = SimulatorConfig::fromFile(scene_yaml);
  {
    ConfigReader r = ConfigReader::fromFile(config_dir + "/segmentation.yaml", overlay("segmentation.yaml"));
    ignoreKeys(r, {"world_frame", "mask_is_target", "tf_timeout", "tf_cache_time"});  // the ROS node's
    mc.segmentation = SegmentationConfig::fromConfig(r);
  }
  {
    ConfigReader r = ConfigReader::fromFile(config_dir + "/fusion.yaml", overlay("fusion.yaml"));
    ignoreKeys(r, {"world_frame", "octomap_every", "digest_period", "resend_period", "resend_batch"});  // ROS only
    mc.fusion = FusionConfig::fromConfig(r);
    mc.fusion.object_size = 0.0;  // from the scene
    r.rejectUnknownKeys();
  }
  {
    ConfigReader r = ConfigReader::fromFile(config_dir + "/prediction.yaml", overlay("prediction.yaml"));
    ignoreKeys(r, {"voxel_size_ratio"});  // the filter's voxel is the fusion's here
    mc.strategy.predictor = PredictorConfig::fromConfig(r);
    r.rejectUnknownKeys();
  }
  if (std::filesystem::exists(config_dir + "/mission.yaml")) {  // one setting for both runners
    ConfigReader r = ConfigReader::fromFile(config_dir + "/mission.yaml", overlay("mission.yaml"));
    ignoreKeys(r, {"voxel_size_ratio", "mission_timeout", "lost_timeout", "title"});  // ROS only
    r.get("coverage_threshold_ratio", &mc.coverage_threshold_ratio);
    r.get("strict_threshold_ratio", &mc.strict_threshold_ratio);
    r.checkPositive("coverage_threshold_ratio", mc.coverage_threshold_ratio);
    r.checkPositive("strict_threshold_ratio", mc.strict_threshold_ratio);
    r.rejectUnknownKeys();
  }
  {
    ConfigReader r = ConfigReader::fromFile(config_dir + "/planner.yaml", overlay("planner.yaml"));
    ignoreKeys(r, {"world_frame", "claim_timeout", "neighbour_timeout", "observation_timeout",
                   "neighbour_observation_timeout", "prediction_timeout", "beacon_period", "resend_claims", "recapture_timeout",
                   "voxel_size_ratio",
                   "results_dir"});
    mc.stopping.read(r);
    ConfigReader p = r.child("planner");
    mc.strategy.planner = NbvPlannerConfig::fromConfig(p);
    p.rejectUnknownKeys();
    r.rejectUnknownKeys();
  }
  return mc;
}

std::size_t observationBytes(const Observation& obs) {
  constexpr std::size_t kHeader = 64, kCloudHeader = 96;  // std_msgs/Header, PointCloud2 fields
  return kHeader + 3 * kCloudHeader +
         12 * (obs.object_points.size() + obs.scene_points.size() + obs.free_ray_ends.size());
}

std::size_t claimBytes(std::size_t voxels) { return 120 + 8 * voxels; }

MissionRunner::MissionRunner(const MissionConfig& config)
    : config_(config), sim_(config.sim), camera_(CameraModel::fromConfig(config.sim.camera)) {
  config_.stopping.camera_range = camera_.maxRange();
  const FusionConfig fc = withObjectSize(config.fusion, sim_.scene().targetSize());
  bytes_sent_.assign(sim_.numRobots(), 0);
  voxel_size_ = fc.effectiveVoxelSize();
  TeamStrategyConfig sc = config.strategy;
  sc.planner.voxel_size = voxel_size_;
  sc.predictor.filter.voxel_size = voxel_size_;
  sc.predictor.filter.object_size = sim_.scene().targetSize();
  sc.planner.object_size = sim_.scene().targetSize();
  sc.planner.visibility.point_spacing = voxel_size_;
  sc.planner.camera = config.sim.camera;
  sc.planner.camera_pitch = config.sim.camera_pitch;
  sc.planner.candidates.team_size = sim_.numRobots();  // view spaces follow the team
  sc.seed = config.sim.seed;
  // The planner is told where the ground is (the ROS planner cannot see the simulator's scene);
  // here both are known, and a ground above the planner's would put views and paths under it.
  if (config.sim.scene.ground_plane.enabled) {
    const double ground = config.sim.scene.ground_plane.height;
    const auto below = [&](const std::string& key, double planner_ground) {
      if (planner_ground < ground - 1e-6)
        throw InputError(key, "is " + std::to_string(planner_ground) + " m, below the scene's ground plane at " +
                                  std::to_string(ground) + " m (scene:ground_plane:height): views and paths would "
                                  "go under the ground; set it to the scene's ground height");
    };
    if (sc.planner.candidates.min_height > -1e8) below("planner:candidates:ground_height", sc.planner.candidates.ground_height);
    below("planner:path_planner:ground_height", sc.planner.path.ground_height);
  }
  strategy_ = TeamStrategy::create(sc);
  // When everyone always hears everyone (central server, or subgraphs without a range limit),
  // every robot integrates the same captures in the same order: one fused state serves them
  // all (the same result, n times less OctoMap insertion).
  const bool one_group = strategy_->sharing() == ObservationSharing::kCentral ||
                         (strategy_->sharing() == ObservationSharing::kSubgraph && (!(config.comm_range > 0.0) || std::isinf(config.comm_range)));
  for (int i = 0; i < sim_.numRobots(); ++i)
    fusion_.push_back(one_group && i > 0 ? fusion_.front() : std::make_shared<ObservationFusion>(fc));
  if (!config.trace_dir.empty()) {
    TraceInfo info;
    info.object_id = config.trace_label.empty() ? config.sim.scene.target.mesh : config.trace_label;
    info.mesh = config.sim.scene.target.mesh;
    info.strategy = sc.type;
    info.team_size = sim_.numRobots();
    info.seed = config.sim.seed;
    info.voxel_size = voxel_size_;
    info.object_box = sim_.scene().targetBounds().cast<double>();
    info.has_ground = config.sim.scene.ground_plane.enabled;
    info.ground_height = config.sim.scene.ground_plane.height;
    trace_ = std::make_unique<MissionTraceWriter>(config.trace_dir, info);
    trace_->groundTruth(sim_.scene().groundTruth());
  }
}

std::vector<std::vector<int>> MissionRunner::groups() const {
  const int n = sim_.numRobots();
  std::vector<std::vector<int>> out;
  switch (strategy_->sharing()) {
    case ObservationSharing::kSubgraph: {
      std::vector<Eigen::Vector3d> positions;
      for (int i = 0; i < n; ++i) positions.push_back(sim_.robot(i).pose.translation());
      return communicationSubgraphs(positions, config_.comm_range);
    }
    case ObservationSharing::kNone:
      for (int i = 0; i < n; ++i) out.push_back({i});
      return out;
    case ObservationSharing::kCentral:
      out.emplace_back();
      for (int i = 0; i < n; ++i) out.back().push_back(i);
      return out;
  }
  return out;
}

void MissionRunner::captureAndShare(const std::vector<int>& robots, int round) {
  const auto group_of = groups();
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
    if (trace_) trace_->capture(id, round, c.sequence, c.T_world_base, obs.object_points);
    for (const auto& g : group_of)
      if (std::find(g.begin(), g.end(), id) != g.end()) {
        for (int member : g) fusion_[member]->integrate(obs);  // no-op for a shared state
        if (g.size() > 1) bytes_sent_[id] += observationBytes(obs);  // broadcast once
      }
  }
}

PointCloud MissionRunner::teamCloud() const {
  VoxelCloud team(voxel_size_);
  for (const auto& f : fusion_) team.insert(f->objectCloud().points());
  return team.points();
}

ReconstructionMetrics MissionRunner::scoreTeam() const {
  const PointCloud team = teamCloud();
  const double size = sim_.scene().targetSize();
  return evaluateReconstruction(sim_.scene().groundTruth(), team, team.size(), size,
                                config_.coverage_threshold_ratio * size, config_.strict_threshold_ratio * size);
}

namespace {
const char* statusName(NbvDecision::Status s) {
  switch (s) {
    case NbvDecision::Status::kChosen: return "chosen";
    case NbvDecision::Status::kNoGain: return "no_gain";
    case NbvDecision::Status::kNoFeasibleCandidate: return "no_feasible_candidate";
  }
  return "?";
}
}  // namespace

std::vector<RoundRecord> MissionRunner::run(const std::function<void(const RoundRecord&)>& progress,
                                            const std::function<void(const RoundSummary&)>& round_done) {
  std::vector<RoundRecord> records;
  const int n = sim_.numRobots();
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  captureAndShare(all, -1);
  std::vector<bool> stopped(n, false);
  std::vector<std::size_t> points_before(n, 0);
  for (int round = 0; std::count(stopped.begin(), stopped.end(), false) > 0; ++round) {
    const std::size_t first_of_round = records.size();
    std::vector<int> moving;
    for (const auto& g : groups()) {
      TeamRoundInput input;
      input.round = round;
      input.ground_truth = &sim_.scene().groundTruth();
      for (int id : g) {  // ascending ids: the sequential greedy order
        if (stopped[id]) continue;
        const std::size_t now = fusion_[id]->pointsSeen();
        const double extent = round > 0 && config_.stopping.tau_follows_view_share
                                  ? largestExtent(fusion_[id]->objectCloud().points()) : 0.0;
        if (round > 0 && config_.stopping.shouldStop(points_before[id], now, round, extent)) {
          stopped[id] = true;
          RoundRecord rec;
          rec.robot = id;
          rec.round = round;
          rec.subgraph_size = static_cast<int>(g.size());
          rec.robot_points = now;
          rec.status = "stopped";
          records.push_back(rec);
          continue;
        }
        points_before[id] = now;
        input.robots.push_back(RobotInput{id, sim_.robot(id).pose, fusion_[id].get()});
      }
      if (input.robots.empty()) continue;
      const TeamRoundResult result = strategy_->decideRound(input);
      for (const RobotPlan& p : result.plans) {
        RoundRecord rec;
        rec.robot = p.robot;
        rec.round = round;
        rec.subgraph_size = static_cast<int>(g.size());
        rec.robot_points = fusion_[p.robot]->pointsSeen();
        rec.status = statusName(p.status);
        rec.planning_ms = p.planning_ms;
        rec.assignment_ms = result.decision_ms;
        rec.assignment_optimal = result.optimal;
        rec.max_gain = p.max_gain;
        rec.fallback = p.fallback;
        rec.view_space = p.view_space;
        if (p.claimed_voxels > 0) bytes_sent_[p.robot] += claimBytes(p.claimed_voxels);
        if (trace_) trace_->plan(round, p);
        if (p.chosen()) {
          rec.gain = p.gain;
          rec.view_index = p.view_index;
          rec.view = p.view.position;
          std::vector<Waypoint> path;
          const auto& w = p.path.waypoints;
          // As the planner nodelet: face along the flight, the view's yaw at the end.
          for (size_t k = 1; k < w.size(); ++k)
            path.push_back(Waypoint{w[k], k + 1 == w.size() ? p.view.yaw : yawFacing(w[k - 1], w[k]),
                                    k + 1 == w.size() ? p.view.pitch : 0.0});
          if (path.empty()) path.push_back({p.view.position, p.view.yaw, p.view.pitch});
          if (trace_) {
            std::vector<Eigen::Vector3d> flown{sim_.robot(p.robot).pose.translation()};
            for (const auto& wp : path) flown.push_back(wp.position);
            trace_->path(p.robot, round, flown);
          }
          sim_.followPath(p.robot, path);
        }
        moving.push_back(p.robot);  // every active robot captures this round (holding: in place)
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
    if (!moving.empty()) captureAndShare(moving, round);
    const ReconstructionMetrics team = scoreTeam();
    std::stable_sort(records.begin() + first_of_round, records.end(),
                     [](const RoundRecord& a, const RoundRecord& b) { return a.robot < b.robot; });
    for (auto& r : records)
      if (r.round == round) {
        r.team = team;
        r.distance_flown = sim_.robot(r.robot).distance_flown;
        r.bytes_sent = bytes_sent_[r.robot];
        if (progress) progress(r);
      }
    if (round_done) round_done(RoundSummary{round, static_cast<int>(moving.size()), n, team});
  }
  if (trace_) {
    int rounds = 0;
    for (const auto& r : records) rounds = std::max(rounds, r.round + 1);
    trace_->finish(rounds);
  }
  return records;
}

std::function<void(const MissionRunner::RoundSummary&)> progressPrinter(int max_iterations) {
  const auto start = std::chrono::steady_clock::now();
  return [start, max_iterations](const MissionRunner::RoundSummary& s) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int left = s.robots_active > 0 ? std::max(0, max_iterations - s.round - 1) : 0;
    std::printf("== round %d done: %d/%d robots active, team points %zu, coverage %.3f, CD-l2 %.5f, %.1f s; "
                "at most %d rounds left (ETA <= %.0f s)\n",
                s.round, s.robots_active, s.robots, s.team.points_seen, s.team.coverage, s.team.cd_l2, elapsed, left,
                elapsed / (s.round + 1) * left);
    std::fflush(stdout);
  };
}

}  // namespace mapnbv
