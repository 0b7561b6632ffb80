#pragma once
// ROS-free MAP-NBV mission in one process (first version of the batch evaluator): the same core
// pieces as the ROS nodes (Simulator, segmentation, ObservationFusion, Predictor, NbvPlanner,
// StoppingRule, communication subgraphs), run in synchronous rounds:
//   capture -> share observations inside the subgraphs (by range at capture time) -> fuse ->
//   per subgraph, robots in ID order: novelty check, predict, decide with the lower IDs' claims
//   -> fly (or teleport) -> next round.
// Evaluation only reads the simulator's ground truth to score each round.
#include <functional>
#include <string>
#include <vector>

#include "mapnbv/completion/predictor.h"
#include "mapnbv/mapping/observation_fusion.h"
#include "mapnbv/metrics/reconstruction_metrics.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/planning/novelty.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/simulator.h"

namespace mapnbv {

struct MissionConfig {
  SimulatorConfig sim;
  SegmentationConfig segmentation;
  FusionConfig fusion;          // object_size is taken from the scene when <= 0
  PredictorConfig predictor;
  NbvPlannerConfig planner;     // voxel_size follows fusion's; camera follows the simulator's
  StoppingRule stopping;
  double comm_range = 0.0;      // metres; <= 0: everyone in one subgraph
  double coverage_threshold_ratio = 0.02;
};

struct RoundRecord {
  int robot = 0;
  int round = 0;
  std::string status;           // chosen | no_gain | no_feasible_candidate | stopped
  std::size_t robot_points = 0; // |S| of the robot's fused cloud
  ReconstructionMetrics team;   // union of all robots' fused clouds vs ground truth
  double distance_flown = 0.0;  // this robot, metres
  double planning_ms = 0.0;
  std::size_t gain = 0, max_gain = 0;
  int view_index = -1;
  Eigen::Vector3d view = Eigen::Vector3d::Zero();
  int subgraph_size = 1;
};

class MissionRunner {
 public:
  explicit MissionRunner(const MissionConfig& config);
  // Runs to the stopping rule; `progress` (optional) gets each record as it is made.
  std::vector<RoundRecord> run(const std::function<void(const RoundRecord&)>& progress = {});
  const Simulator& simulator() const { return sim_; }
  PointCloud teamCloud() const;

 private:
  void captureAndShare(const std::vector<int>& robots);
  ReconstructionMetrics scoreTeam() const;

  MissionConfig config_;
  Simulator sim_;
  CameraModel camera_;
  std::vector<ObservationFusion> fusion_;
  std::unique_ptr<Predictor> predictor_;
  std::unique_ptr<NbvPlanner> planner_;
  double voxel_size_ = 0.2;
};

}  // namespace mapnbv
