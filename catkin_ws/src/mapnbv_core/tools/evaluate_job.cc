#include "evaluate_job.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include "mapnbv/evaluation/mission_runner.h"
#include "mapnbv/mapping/point_cloud_io.h"

namespace mapnbv {
namespace evaluate {
namespace fs = std::filesystem;

const char* kRoundsHeader =
    "object,class,source,strategy,team_size,seed,robot_id,round,status,robot_points_seen,team_points_seen,cd_l2,"
    "coverage,distance_flown,planning_ms,assignment_ms,bytes_sent,gain,view_index,subgraph_size,team_distance_flown,"
    "coverage_strict,fscore_strict,cd_l2_accuracy";
const char* kRunsHeader =
    "object,class,source,strategy,team_size,seed,rounds,team_points_seen,cd_l2,coverage,distance_flown_total,"
    "distance_flown_max,planning_ms_mean,assignment_ms_mean,assignment_optimal,bytes_sent_total,wall_s,coverage_strict,"
    "fscore_strict,cd_l2_accuracy,fallbacks,commit";

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string jobStem(const Job& j) {
  return "runs/" + j.object.id + "/" + j.strategy.name + "_n" + std::to_string(j.team_size) + "_s" + std::to_string(j.seed);
}

void writeJobFile(const fs::path& path, const Job& j, const Settings& s) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "object" << YAML::Value << YAML::BeginMap << YAML::Key << "id" << YAML::Value << j.object.id
    << YAML::Key << "class" << YAML::Value << j.object.cls << YAML::Key << "source" << YAML::Value << j.object.source
    << YAML::Key << "mesh" << YAML::Value << j.object.mesh << YAML::Key << "up_axis" << YAML::Value << j.object.up_axis
    << YAML::Key << "size" << YAML::Value << j.object.size << YAML::Key << "scale" << YAML::Value << j.object.scale
    << YAML::EndMap;
  e << YAML::Key << "strategy_name" << YAML::Value << j.strategy.name;
  e << YAML::Key << "strategy" << YAML::Value << j.strategy.node;
  e << YAML::Key << "team_size" << YAML::Value << j.team_size << YAML::Key << "seed" << YAML::Value << j.seed;
  e << YAML::Key << "scene" << YAML::Value << s.scene << YAML::Key << "config_dir" << YAML::Value << s.config_dir
    << YAML::Key << "model" << YAML::Value << s.model << YAML::Key << "motion_mode" << YAML::Value << s.motion_mode
    << YAML::Key << "comm_range" << YAML::Value << s.comm_range << YAML::Key << "max_iterations" << YAML::Value
    << s.max_iterations << YAML::Key << "threads" << YAML::Value << s.threads_per_job << YAML::Key << "trace"
    << YAML::Value << s.trace << YAML::Key << "commit" << YAML::Value << s.commit;
  e << YAML::EndMap;
  std::ofstream(path) << e.c_str() << "\n";
}

// The commit of the source tree the results come from ("+dirty" with uncommitted changes), so a
// committed result says what made it; "unknown" outside a git checkout.
std::string sourceCommit() {
  const std::string repo = std::string(MAPNBV_CONFIG_DIR) + "/..";
  auto run = [](const std::string& cmd) {
    std::string out;
    if (FILE* f = popen(cmd.c_str(), "r")) {
      char buf[256];
      while (std::fgets(buf, sizeof buf, f)) out += buf;
      if (pclose(f) != 0) return std::string();
    }
    return out;
  };
  std::string head = run("git -C '" + repo + "' rev-parse --short=12 HEAD 2>/dev/null");
  while (!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
  if (head.empty()) return "unknown";
  const std::string dirty = run("git -C '" + repo + "' status --porcelain --untracked-files=no -- catkin_ws config models_onnx 2>/dev/null");
  return head + (dirty.empty() ? "" : "+dirty");
}

// Builds the mission of a job: the base scene with the job's object as target.
MissionConfig missionOf(const YAML::Node& job, const std::string& job_path) {
  // A strategy may run under a profile of the config (e.g. `profile: paper`).
  const std::string profile = job["strategy"]["profile"] ? job["strategy"]["profile"].as<std::string>() : "";
  MissionConfig mc =
      MissionConfig::fromConfigDir(job["scene"].as<std::string>(), job["config_dir"].as<std::string>(), profile);
  const YAML::Node o = job["object"];
  mc.sim.scene.target.mesh = o["mesh"].as<std::string>();
  mc.sim.scene.target.placement.up_axis = o["up_axis"].as<std::string>();
  mc.sim.scene.target.placement.size = o["size"].as<double>();
  mc.sim.scene.target.placement.scale = o["scale"].as<double>();
  mc.sim.num_robots = job["team_size"].as<int>();
  mc.sim.seed = job["seed"].as<std::uint64_t>();
  mc.sim.motion_mode = job["motion_mode"].as<std::string>();
  const int threads = job["threads"].as<int>();
  mc.sim.render_threads = threads;
  mc.comm_range = job["comm_range"].as<double>();
  const int max_iterations = job["max_iterations"].as<int>();
  if (max_iterations > 0) mc.stopping.max_iterations = max_iterations;
  // The strategy map: type, its own keys, and an optional predictor override.
  YAML::Node sn = YAML::Clone(job["strategy"]);
  sn.remove("profile");
  if (sn["tau"]) {  // the novelty stop's tau for this strategy (checked when the experiment was read)
    mc.stopping.tau = sn["tau"].as<double>();
    sn.remove("tau");
  }
  if (sn["predictor"]) {
    mc.strategy.predictor.type = sn["predictor"].as<std::string>();
    sn.remove("predictor");
  }
  ConfigReader r(sn, job_path + ":strategy");
  mc.strategy.readStrategyKeys(r);
  r.rejectUnknownKeys();
  mc.strategy.predictor.model_path = job["model"].as<std::string>();
  mc.strategy.predictor.threads = threads;
  mc.strategy.planner.threads = threads;
  if (job["trace"] && job["trace"].as<bool>()) {
    const std::string stem = job_path.substr(0, job_path.size() - std::string(".job.yaml").size());
    mc.trace_dir = stem + ".trace";
    mc.trace_label = o["id"].as<std::string>();
  }
  return mc;
}

// Worker: one mission, results written next to the job file (atomically, by rename).
int runJob(const std::string& job_path) {
  const auto t0 = std::chrono::steady_clock::now();
  YAML::Node job;
  try {
    job = YAML::LoadFile(job_path);
  } catch (const YAML::Exception& e) {
    std::fprintf(stderr, "%s: not valid YAML: %s\n", job_path.c_str(), e.what());
    return 1;
  }
  try {
    const MissionConfig mc = missionOf(job, job_path);
    const std::string stem = job_path.substr(0, job_path.size() - std::string(".job.yaml").size());
    const YAML::Node o = job["object"];
    const std::string prefix = csvField(o["id"].as<std::string>()) + "," + csvField(o["class"].as<std::string>()) + "," +
                               csvField(o["source"].as<std::string>()) + "," + csvField(job["strategy_name"].as<std::string>()) +
                               "," + std::to_string(mc.sim.num_robots) + "," + std::to_string(mc.sim.seed);
    std::printf("mission: %s (%s), strategy %s, %d robots, seed %llu, %s mode\n", o["id"].as<std::string>().c_str(),
                mc.sim.scene.target.mesh.c_str(), job["strategy_name"].as<std::string>().c_str(), mc.sim.num_robots,
                static_cast<unsigned long long>(mc.sim.seed), mc.sim.motion_mode.c_str());
    MissionRunner runner(mc);
    std::ofstream rounds(stem + ".rounds.csv.tmp");
    rounds << kRoundsHeader << "\n";
    std::map<int, double> flown_now;  // each robot's distance so far: the team's after this record
    const auto records = runner.run([&](const RoundRecord& r) {
      flown_now[r.robot] = r.distance_flown;
      double team_flown = 0.0;
      for (const auto& kv : flown_now) team_flown += kv.second;
      std::printf("[round %2d] robot %d %-22s robot points %6zu  team points %6zu  coverage %.3f  CD-l2 %.5f  flown %6.1f m  %6.0f ms%s%s%s%s\n",
                  r.round, r.robot, r.status.c_str(), r.robot_points, r.team.points_seen, r.team.coverage, r.team.cd_l2,
                  r.distance_flown, r.planning_ms, r.view_space.empty() ? "" : "  views: ", r.view_space.c_str(),
                  r.fallback.empty() ? "" : "  fallback: ", r.fallback.c_str());
      std::fflush(stdout);
      rounds << prefix << "," << r.robot << "," << r.round << "," << r.status << "," << r.robot_points << ","
             << r.team.points_seen << "," << r.team.cd_l2 << "," << r.team.coverage << "," << r.distance_flown << ","
             << r.planning_ms << "," << r.assignment_ms << "," << r.bytes_sent << "," << r.gain << "," << r.view_index
             << "," << r.subgraph_size << "," << team_flown << "," << r.team.coverage_strict << "," << r.team.fscore_strict
             << "," << r.team.cd_l2_accuracy << "\n";
    }, progressPrinter(mc.stopping.max_iterations));
    rounds.close();
    // Summary of the mission at stop.
    std::set<int> decided_rounds;
    std::map<int, double> round_ms;
    std::map<int, double> flown;
    std::map<int, std::size_t> bytes;
    double planning_sum = 0.0;
    int decisions = 0;
    bool optimal = true;
    int fallbacks = 0;
    for (const auto& r : records) {
      fallbacks += !r.fallback.empty();
      flown[r.robot] = r.distance_flown;
      bytes[r.robot] = r.bytes_sent;
      if (r.status == "stopped") continue;
      decided_rounds.insert(r.round);
      round_ms[r.round] = std::max(round_ms[r.round], r.assignment_ms);  // groups decide in parallel
      planning_sum += r.planning_ms;
      ++decisions;
      optimal = optimal && r.assignment_optimal;
    }
    double flown_total = 0.0, flown_max = 0.0, assign_sum = 0.0;
    std::size_t bytes_total = 0;
    for (const auto& kv : flown) flown_total += kv.second, flown_max = std::max(flown_max, kv.second);
    for (const auto& kv : bytes) bytes_total += kv.second;
    for (const auto& kv : round_ms) assign_sum += kv.second;
    const auto& last = records.back().team;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string type = job["strategy"]["type"].as<std::string>();
    {
      std::ofstream run(stem + ".run.csv.tmp");
      run << kRunsHeader << "\n"
          << prefix << "," << decided_rounds.size() << "," << last.points_seen << "," << last.cd_l2 << "," << last.coverage
          << "," << flown_total << "," << flown_max << "," << (decisions ? planning_sum / decisions : 0.0) << ","
          << (round_ms.empty() ? 0.0 : assign_sum / round_ms.size()) << ","
          << (type == "centralized_optimal" ? (optimal ? "1" : "0") : "") << "," << bytes_total << "," << wall << ","
          << last.coverage_strict << "," << last.fscore_strict << "," << last.cd_l2_accuracy << "," << fallbacks << ","
          << (job["commit"] ? job["commit"].as<std::string>() : std::string("unknown")) << "\n";
    }
    writePly(stem + ".ply", runner.teamCloud());
    fs::rename(stem + ".rounds.csv.tmp", stem + ".rounds.csv");
    fs::rename(stem + ".run.csv.tmp", stem + ".run.csv");  // last: its presence marks the run done
    std::printf("final: %zu points seen, CD-l2 %.5f m^2, coverage %.3f, %zu rounds, %.1f s\n", last.points_seen, last.cd_l2,
                last.coverage, decided_rounds.size(), wall);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mapnbv_evaluate: %s: %s\n", job_path.c_str(), e.what());
    return 1;
  }
  return 0;
}

std::string readRunRow(const fs::path& p) {
  std::ifstream in(p);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  return row;
}

std::vector<std::string> splitCsv(const std::string& row) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char c : row) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.push_back(cur), cur.clear();
    else cur += c;
  }
  out.push_back(cur);
  return out;
}

}  // namespace evaluate
}  // namespace mapnbv
