#pragma once
// ROS-free multi-robot mission in one process (the batch evaluator's unit of work): the same core
// pieces as the ROS nodes (Simulator, segmentation, ObservationFusion, Predictor, NbvPlanner,
// StoppingRule, communication subgraphs), run in synchronous rounds:
//   capture -> share observations as the team strategy says (inside subgraphs by range at
//   capture time, nobody, or a central server) -> fuse -> per decision group (subgraph, single
//   robot, or the whole team): novelty check, then the strategy decides the group's views ->
//   fly (or teleport) -> next round.
// With strategy map_nbv this is the ROS pipeline's mission (tests/ros_batch_agreement).
// Evaluation only reads the simulator's ground truth to score each round (and the oracle's
// prediction).
#include <functional>
#include <string>
#include <vector>

#include "mapnbv/completion/predictor.h"
#include "mapnbv/evaluation/mission_trace.h"
#include "mapnbv/mapping/observation_fusion.h"
#include "mapnbv/metrics/reconstruction_metrics.h"
#include "mapnbv/planning/novelty.h"
#include "mapnbv/planning/team_strategy.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/simulator.h"

namespace mapnbv {

struct MissionConfig {
  SimulatorConfig sim;
  SegmentationConfig segmentation;
  FusionConfig fusion;          // object_size is taken from the scene when <= 0
  TeamStrategyConfig strategy;  // planner: voxel_size follows fusion's, camera the simulator's
  StoppingRule stopping;
  double comm_range = 0.0;      // metres; <= 0: everyone in one subgraph
  double coverage_threshold_ratio = 0.02;  // config/mission.yaml, as the ROS mission monitor
  double strict_threshold_ratio = 0.01;    // the strict metrics (ReconstructionMetrics)
  std::string trace_dir;        // non-empty: write a mission trace there (evaluation/mission_trace.h)
  std::string trace_label;      // object id in the trace

  // The ROS nodes' YAML files in `config_dir` (segmentation, fusion, prediction, planner, and the
  // metrics of mission.yaml; their ROS-only keys are read and ignored) plus the simulator YAML
  // `scene_yaml`. Strategy: map_nbv. `profile` (non-empty): the files of
  // config_dir/profiles/<profile>/ are merged over those of the same name (e.g. `paper`: the
  // paper exactly); an unknown profile is an InputError.
  static MissionConfig fromConfigDir(const std::string& scene_yaml, const std::string& config_dir,
                                     const std::string& profile = "");
};

// Approximate radio payload of the messages (ROS serialisation of mapnbv_msgs), for the
// bytes-sent accounting: 12 bytes a point, 8 a claimed voxel, plus headers.
std::size_t observationBytes(const Observation& obs);
std::size_t claimBytes(std::size_t voxels);

struct RoundRecord {
  int robot = 0;
  int round = 0;
  std::string status;           // chosen | no_gain | no_feasible_candidate | stopped
  std::size_t robot_points = 0; // |S| of the robot's fused cloud
  ReconstructionMetrics team;   // union of all robots' fused clouds vs ground truth
  double distance_flown = 0.0;  // this robot, metres
  double planning_ms = 0.0;     // this robot's decision
  double assignment_ms = 0.0;   // its decision group's, this round (TeamRoundResult::decision_ms)
  bool assignment_optimal = true;
  std::size_t bytes_sent = 0;   // this robot, cumulative: observations and claims it broadcast
  std::size_t gain = 0, max_gain = 0;
  int view_index = -1;
  Eigen::Vector3d view = Eigen::Vector3d::Zero();
  int subgraph_size = 1;
  std::string fallback;         // non-empty: the planner decided on its fallback prediction (why)
  std::string view_space;       // non-empty: its views were another view space's than the configured one
};

class MissionRunner {
 public:
  explicit MissionRunner(const MissionConfig& config);
  // Runs to the stopping rule; `progress` (optional) gets each record as it is made,
  // `round_done` (optional) a summary after each round's captures.
  struct RoundSummary {
    int round = 0;
    int robots_active = 0;  // robots that decided this round (not stopped)
    int robots = 0;
    ReconstructionMetrics team;
  };
  std::vector<RoundRecord> run(const std::function<void(const RoundRecord&)>& progress = {},
                               const std::function<void(const RoundSummary&)>& round_done = {});
  const Simulator& simulator() const { return sim_; }
  PointCloud teamCloud() const;
  const ObservationFusion& fusion(int robot) const { return *fusion_.at(robot); }
  const TeamStrategy& strategy() const { return *strategy_; }

 private:
  void captureAndShare(const std::vector<int>& robots, int round);
  std::vector<std::vector<int>> groups() const;  // who shares / decides together now
  ReconstructionMetrics scoreTeam() const;

  MissionConfig config_;
  Simulator sim_;
  CameraModel camera_;
  std::vector<std::shared_ptr<ObservationFusion>> fusion_;  // per robot (may be shared)
  std::unique_ptr<TeamStrategy> strategy_;
  std::vector<std::size_t> bytes_sent_;
  std::unique_ptr<MissionTraceWriter> trace_;
  double voxel_size_ = 0.2;
};

// Progress callback for run(): prints one line per round (robots active, what the team has, and
// an upper bound on what is left from max_iterations and the time per round so far).
std::function<void(const MissionRunner::RoundSummary&)> progressPrinter(int max_iterations);

}  // namespace mapnbv
