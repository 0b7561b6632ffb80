#pragma once
// Mission trace: what a mission did, round by round, saved so it can be looked at later (the
// viewer mapnbv_render_trace in mapnbv_viz draws it; paper Fig. 1 and Fig. 5). Written by the
// batch evaluator (mapnbv_evaluate --trace, mapnbv_run_mission --trace DIR). Folder layout:
//
//   trace.yaml        object: id, mesh; strategy; team_size; seed; voxel_size (m);
//                     object_min, object_max ([x, y, z] of the target's bounding box, world);
//                     ground_height (m, or null without ground); rounds (number of rounds)
//   captures.csv      robot_id,round,sequence,x,y,z,yaw,points,file
//                     one row per capture: the camera pose and the capture's object points
//                     (world frame) in `file` (relative, captures/r<i>_c<seq>.ply). Round r's
//                     captures are taken after round r's flight; the initial capture of each
//                     robot has round -1.
//   predictions.csv   robot_id,round,points,file    (predictions/round_<t>_r<i>.ply: the
//                     prediction robot i planned on in round t; strategies without one: none)
//   candidates.csv    robot_id,round,index,x,y,z,yaw,pitch,gain,feasible,chosen
//                     every candidate view a robot scored in a round; feasible: 1 reachable,
//                     0 unreachable, -1 not planned; chosen: 1 for the view it flew to
//   paths.csv         robot_id,round,k,x,y,z   waypoints flown in round t (k = 0: the start)
//   ground_truth.ply  the target's ground-truth surface samples (evaluation only)
// PLY files are what mapping/point_cloud_io.h writes and reads (xyz float).
#include <fstream>
#include <string>

#include "mapnbv/common/types.h"
#include "mapnbv/planning/team_strategy.h"

namespace mapnbv {

struct TraceInfo {
  std::string object_id, mesh, strategy;
  int team_size = 0;
  std::uint64_t seed = 0;
  double voxel_size = 0.0;
  Eigen::AlignedBox3d object_box;
  bool has_ground = false;
  double ground_height = 0.0;
};

class MissionTraceWriter {
 public:
  // Creates `dir` (and its sub-folders); throws InputError naming it when it cannot.
  MissionTraceWriter(const std::string& dir, const TraceInfo& info);
  void capture(int robot, int round, std::uint64_t sequence, const Transform& T_world_base, const PointCloud& object_points);
  void prediction(int robot, int round, const PointCloud& predicted);
  void plan(int round, const RobotPlan& plan);
  void path(int robot, int round, const std::vector<Eigen::Vector3d>& waypoints);
  void groundTruth(const PointCloud& points);
  // Writes trace.yaml with the number of rounds (call at the end; files are flushed as written).
  void finish(int rounds);

 private:
  std::string dir_;
  TraceInfo info_;
  std::ofstream captures_, predictions_, candidates_, paths_;
};

}  // namespace mapnbv
