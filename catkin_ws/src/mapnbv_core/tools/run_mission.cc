// One batch mission without ROS (the same core code as the nodes; mapnbv_evaluate runs many),
// reading the same YAML files as the ROS launch:
//   mapnbv_run_mission --scene config/default_scene.yaml [--config-dir config] [--robots 2]
//       [--seed 1] [--mode fly|teleport] [--comm-range 0] [--predictor network|mirror|principal_symmetry|none]
//       [--strategy map_nbv|io_ip|centralized_greedy|centralized_optimal|frontier|oracle|random]
//       [--model models_onnx/completion.onnx] [--out results/batch/metrics.csv] [--trace DIR]
// Prints a progress line per robot and round and writes one CSV row per robot per round.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "mapnbv/common/command_line.h"
#include "mapnbv/evaluation/mission_runner.h"
#include "mapnbv/mapping/point_cloud_io.h"

using namespace mapnbv;

namespace {
const char* kUsage =
    "usage: mapnbv_run_mission [--scene config/default_scene.yaml] [--config-dir config] [--profile paper]\n"
    "  [--robots N]\n"
    "  [--seed S] [--mode fly|teleport] [--comm-range M (0: unlimited)]\n"
    "  [--predictor network|mirror|principal_symmetry|none] [--model models_onnx/completion.onnx]\n"
    "  [--strategy map_nbv|io_ip|centralized_greedy|centralized_optimal|frontier|oracle|random]\n"
    "  [--out results/batch/metrics.csv] [--trace DIR]\n"
    "One MAP-NBV mission without ROS, from the same YAML files as the ROS launch; prints a line per\n"
    "robot and round and a progress line per round, writes one CSV row per robot per round.\n";
}  // namespace

int main(int argc, char** argv) {
  std::string scene, config_dir = MAPNBV_CONFIG_DIR, mode, predictor, model = MAPNBV_DEFAULT_MODEL, out, strategy, trace,
      profile;
  int robots = -1, seed = -1;
  double range = 0.0;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    const std::string& a = p.flag();
    if (a == "--scene") scene = p.value();
    else if (a == "--config-dir") config_dir = p.value();
    else if (a == "--profile") profile = p.value();
    else if (a == "--robots") robots = p.intIn(1, 1000);
    else if (a == "--seed") seed = p.intIn(0, 2000000000);
    else if (a == "--mode") mode = p.value();
    else if (a == "--comm-range") range = p.doubleIn(0.0, 1e9);
    else if (a == "--predictor") predictor = p.value();
    else if (a == "--strategy") strategy = p.value();
    else if (a == "--trace") trace = p.value();
    else if (a == "--model") model = p.value();
    else if (a == "--out") out = p.value();
    else p.unknown();
  }
  if (scene.empty()) scene = config_dir + "/default_scene.yaml";
  try {
    MissionConfig mc = MissionConfig::fromConfigDir(scene, config_dir, profile);
    if (robots > 0) mc.sim.num_robots = robots;
    if (seed >= 0) mc.sim.seed = static_cast<std::uint64_t>(seed);
    if (!mode.empty()) {
      if (mode != "fly" && mode != "teleport") throw InputError("--mode", "expected fly or teleport");
      mc.sim.motion_mode = mode;
    }
    mc.comm_range = range;
    if (!predictor.empty()) mc.strategy.predictor.type = predictor;
    mc.strategy.predictor.model_path = model;
    if (!strategy.empty()) mc.strategy.type = strategy;
    mc.trace_dir = trace;
    std::printf("mission: %s, %d robots, %s mode, seed %llu, strategy %s, predictor %s, comm range %s\n", scene.c_str(),
                mc.sim.num_robots, mc.sim.motion_mode.c_str(), static_cast<unsigned long long>(mc.sim.seed),
                mc.strategy.type.c_str(), mc.strategy.predictor.type.c_str(),
                range > 0 ? std::to_string(range).c_str() : "unlimited");
    MissionRunner runner(mc);
    std::ofstream csv;
    if (!out.empty()) {
      std::filesystem::create_directories(std::filesystem::absolute(out).parent_path());
      csv.open(out);
      csv << "robot_id,round,status,robot_points_seen,team_points_seen,cd_l2,cd_mean,cd_l2_normalized,coverage,"
             "distance_flown,planning_ms,gain,max_gain,view_index,subgraph_size,view_x,view_y,view_z\n";
    }
    const auto records = runner.run([&](const RoundRecord& r) {
      std::printf("[round %2d] robot %d %-22s robot points %6zu  team points %6zu  coverage %.3f  CD-l2 %.5f  flown %6.1f m  %5.0f ms%s%s%s%s\n",
                  r.round, r.robot, r.status.c_str(), r.robot_points, r.team.points_seen, r.team.coverage, r.team.cd_l2,
                  r.distance_flown, r.planning_ms, r.view_space.empty() ? "" : "  views: ", r.view_space.c_str(),
                  r.fallback.empty() ? "" : "  fallback: ", r.fallback.c_str());
      std::fflush(stdout);
      if (csv.is_open())
        csv << r.robot << "," << r.round << "," << r.status << "," << r.robot_points << "," << r.team.points_seen << ","
            << r.team.cd_l2 << "," << r.team.cd_mean << "," << r.team.cd_l2_normalized << "," << r.team.coverage << ","
            << r.distance_flown << "," << r.planning_ms << "," << r.gain << "," << r.max_gain << "," << r.view_index
            << "," << r.subgraph_size << "," << r.view.x() << "," << r.view.y() << "," << r.view.z() << "\n";
    }, progressPrinter(mc.stopping.max_iterations));
    if (!out.empty()) writePly(std::filesystem::path(out).replace_extension(".ply").string(), runner.teamCloud());
    const auto& last = records.back().team;
    std::printf("final: %zu points seen, CD-l2 %.5f m^2, coverage %.3f\n", last.points_seen, last.cd_l2, last.coverage);
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_run_mission: %s\n", e.what());
    return 1;
  }
  return 0;
}
