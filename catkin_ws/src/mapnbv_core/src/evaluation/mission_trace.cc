#include "mapnbv/evaluation/mission_trace.h"

#include <filesystem>
#include <iomanip>

#include <yaml-cpp/yaml.h>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/mapping/point_cloud_io.h"

namespace mapnbv {

namespace fs = std::filesystem;

namespace {
std::ofstream openCsv(const std::string& path, const char* header) {
  std::ofstream f(path);
  if (!f) throw InputError(path, "cannot write the mission trace here");
  f << std::setprecision(9) << header << "\n";
  return f;
}
}  // namespace

MissionTraceWriter::MissionTraceWriter(const std::string& dir, const TraceInfo& info) : dir_(dir), info_(info) {
  std::error_code ec;
  for (const char* sub : {"captures", "predictions"}) fs::create_directories(fs::path(dir) / sub, ec);
  if (ec) throw InputError(dir, "cannot create the mission trace folder: " + ec.message());
  captures_ = openCsv(dir + "/captures.csv", "robot_id,round,sequence,x,y,z,yaw,points,file");
  predictions_ = openCsv(dir + "/predictions.csv", "robot_id,round,points,file");
  candidates_ = openCsv(dir + "/candidates.csv", "robot_id,round,index,x,y,z,yaw,pitch,gain,feasible,chosen");
  paths_ = openCsv(dir + "/paths.csv", "robot_id,round,k,x,y,z");
}

void MissionTraceWriter::capture(int robot, int round, std::uint64_t sequence, const Transform& T_world_base,
                                 const PointCloud& object_points) {
  const std::string file = "captures/r" + std::to_string(robot) + "_c" + std::to_string(sequence) + ".ply";
  writePly(dir_ + "/" + file, object_points);
  const Eigen::Vector3d p = T_world_base.translation();
  captures_ << robot << "," << round << "," << sequence << "," << p.x() << "," << p.y() << "," << p.z() << ","
            << yawOf(T_world_base) << "," << object_points.size() << "," << file << "\n";
  captures_.flush();
}

void MissionTraceWriter::prediction(int robot, int round, const PointCloud& predicted) {
  const std::string file = "predictions/round_" + std::to_string(round) + "_r" + std::to_string(robot) + ".ply";
  writePly(dir_ + "/" + file, predicted);
  predictions_ << robot << "," << round << "," << predicted.size() << "," << file << "\n";
  predictions_.flush();
}

void MissionTraceWriter::plan(int round, const RobotPlan& plan) {
  if (plan.prediction) prediction(plan.robot, round, *plan.prediction);
  for (size_t k = 0; k < plan.candidates.size(); ++k) {
    const CandidateSummary& c = plan.candidates[k];
    candidates_ << plan.robot << "," << round << "," << k << "," << c.view.position.x() << "," << c.view.position.y()
                << "," << c.view.position.z() << "," << c.view.yaw << "," << c.view.pitch << "," << c.gain << ","
                << c.feasible << "," << (plan.chosen() && static_cast<int>(k) == plan.view_index ? 1 : 0) << "\n";
  }
  candidates_.flush();
}

void MissionTraceWriter::path(int robot, int round, const std::vector<Eigen::Vector3d>& waypoints) {
  for (size_t k = 0; k < waypoints.size(); ++k)
    paths_ << robot << "," << round << "," << k << "," << waypoints[k].x() << "," << waypoints[k].y() << ","
           << waypoints[k].z() << "\n";
  paths_.flush();
}

void MissionTraceWriter::groundTruth(const PointCloud& points) { writePly(dir_ + "/ground_truth.ply", points); }

void MissionTraceWriter::finish(int rounds) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "object" << YAML::Value << YAML::BeginMap << YAML::Key << "id" << YAML::Value << info_.object_id
    << YAML::Key << "mesh" << YAML::Value << info_.mesh << YAML::EndMap;
  e << YAML::Key << "strategy" << YAML::Value << info_.strategy;
  e << YAML::Key << "team_size" << YAML::Value << info_.team_size;
  e << YAML::Key << "seed" << YAML::Value << info_.seed;
  e << YAML::Key << "voxel_size" << YAML::Value << info_.voxel_size;
  const Eigen::Vector3d lo = info_.object_box.min(), hi = info_.object_box.max();
  e << YAML::Key << "object_min" << YAML::Value << YAML::Flow << std::vector<double>{lo.x(), lo.y(), lo.z()};
  e << YAML::Key << "object_max" << YAML::Value << YAML::Flow << std::vector<double>{hi.x(), hi.y(), hi.z()};
  e << YAML::Key << "ground_height" << YAML::Value;
  if (info_.has_ground) e << info_.ground_height;
  else e << YAML::Null;
  e << YAML::Key << "rounds" << YAML::Value << rounds;
  e << YAML::EndMap;
  std::ofstream f(dir_ + "/trace.yaml");
  f << "# mission trace (format: mapnbv_core/include/mapnbv/evaluation/mission_trace.h)\n" << e.c_str() << "\n";
}

}  // namespace mapnbv
