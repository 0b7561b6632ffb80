// Batch evaluator: runs headless missions over objects x strategies x team sizes x seeds, as fast
// as the CPU allows, and writes the benchmark tables that mapnbv_evaluation/make_report.py turns
// into REPORT.md.
//
//   mapnbv_evaluate --experiment config/benchmark.yaml [--out DIR] [--jobs N]
//       [--objects MANIFEST_OR_FOLDER]... [--up-axis z] [--size 20 | --size 0 --scale 0.01]
//       [--per-class N] [--class NAME]
//       [--strategies map_nbv,frontier] [--team-sizes 2,4,6] [--seeds 1,2] [--only OBJECT_ID,...]
//       [--trace] [--no-merge] [--force] [--list]
//
// Objects come from manifests (data/procedural/manifest.yaml, data/flightgear/manifest.yaml) or
// from any folder of meshes (obj, ply, stl, off, ac, dae, 3ds, fbx, gltf, glb) with an up axis
// and a target size (`--objects ~/my_meshes --up-axis y --size 30`) or the file's units times a
// scale (`--size 0 --scale 0.001` for millimetres). `--class` filters a manifest by class and
// labels the objects of a folder (default: each file's folder name).
// Each mission runs in its own worker process (this binary with --run-job), `jobs` at a time, so
// runs are independent (OMPL and the simulator are seeded per process) and use all cores.
// Resumable: a run whose results exist is skipped (unless --force). --trace also saves each
// mission's trace (evaluation/mission_trace.h; mapnbv_render_trace draws it), rerunning finished
// runs that have none (missions are deterministic: the numbers stay the same); --no-merge leaves
// rounds.csv / runs.csv as they are (for a partial rerun of a larger experiment). Output folder:
//   runs/<object>/<strategy>_n<team>_s<seed>.{job.yaml,rounds.csv,run.csv,ply,log,trace/}
//   rounds.csv  one row per robot per planning round (all runs)
//   runs.csv    one row per mission
//   experiment.yaml  the experiment as run (objects resolved)
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "mapnbv/common/command_line.h"
#include "mapnbv/evaluation/mission_runner.h"
#include "mapnbv/mapping/point_cloud_io.h"

using namespace mapnbv;
namespace fs = std::filesystem;

namespace {

const char* kRoundsHeader =
    "object,class,source,strategy,team_size,seed,robot_id,round,status,robot_points_seen,team_points_seen,cd_l2,"
    "coverage,distance_flown,planning_ms,assignment_ms,bytes_sent,gain,view_index,subgraph_size";
const char* kRunsHeader =
    "object,class,source,strategy,team_size,seed,rounds,team_points_seen,cd_l2,coverage,distance_flown_total,"
    "distance_flown_max,planning_ms_mean,assignment_ms_mean,assignment_optimal,bytes_sent_total,wall_s";

struct ObjectSpec {
  std::string id, cls, source, mesh, up_axis = "z";
  double size = 20.0;  // > 0: longest side scaled to this (metres); 0: file units times `scale`
  double scale = 1.0;
};

struct StrategySpec {
  std::string name;  // label in the tables (default: the type)
  YAML::Node node;   // type + strategy keys (+ predictor override)
};

struct Job {
  ObjectSpec object;
  StrategySpec strategy;
  int team_size = 2;
  int seed = 1;
  std::string stem;  // runs/<object>/<strategy>_n<k>_s<seed>
};

struct Settings {
  std::string scene, config_dir, model, motion_mode, title;
  double comm_range = 0.0;
  int max_iterations = -1;
  int threads_per_job = 1;
  bool trace = false;
};

const char* kUsage =
    "usage: mapnbv_evaluate [--experiment config/benchmark.yaml] [--out DIR] [--jobs N]\n"
    "  [--objects MANIFEST_OR_FOLDER]... [--up-axis z] [--size 20 | --size 0 --scale 0.01]\n"
    "  [--per-class N] [--class NAME] [--strategies map_nbv,frontier] [--team-sizes 2,4,6]\n"
    "  [--seeds 1,2] [--only OBJECT_ID,...] [--trace] [--no-merge] [--force] [--list]\n"
    "Batch evaluator: missions over objects x strategies x team sizes x seeds, one worker process\n"
    "each; resumable; writes rounds.csv, runs.csv and experiment.yaml (see tools/evaluate.cc).\n";

[[noreturn]] void usage(const std::string& message) {
  std::fprintf(stderr, "mapnbv_evaluate: %s\n%s", message.c_str(), kUsage);
  std::exit(2);
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int parseInt(const std::string& what, const std::string& s) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end) usage(what + ": expected an integer, got '" + s + "'");
  return static_cast<int>(v);
}

double parseDouble(const std::string& what, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end || !std::isfinite(v)) usage(what + ": expected a number, got '" + s + "'");
  return v;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

bool isMeshFile(const fs::path& p) {
  static const std::set<std::string> ext = {".obj", ".ply", ".stl", ".off", ".ac", ".dae", ".3ds", ".fbx", ".gltf", ".glb"};
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), ::tolower);
  return ext.count(e) > 0;
}

// Objects of one `objects:` entry (a manifest written by our data scripts, or a mesh folder).
std::vector<ObjectSpec> readObjectSource(const std::string& path, const std::string& where, const std::string& up_axis,
                                         double size, double scale, int per_class, const std::string& only_class,
                                         const std::string& source_name) {
  std::vector<ObjectSpec> out;
  if (!fs::exists(path))
    throw InputError(where, "'" + path + "' does not exist (generate the data first: see models_onnx/DATA.md)");
  const std::string source = !source_name.empty() ? source_name : fs::path(path).parent_path().filename().string();
  if (fs::is_directory(path)) {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(path))
      if (e.is_regular_file() && isMeshFile(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(where, "folder '" + path + "' holds no mesh files (obj, ply, stl, off, ac, dae, ...)");
    for (const auto& f : files) {
      ObjectSpec o;
      o.id = f.stem().string();
      o.cls = only_class.empty() ? f.parent_path().filename().string() : only_class;
      o.source = fs::path(path).filename().string();
      o.mesh = fs::absolute(f).string();
      o.up_axis = up_axis;
      o.size = size;
      o.scale = scale;
      out.push_back(o);
    }
  } else {
    YAML::Node root;
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw InputError(path, std::string("not valid YAML: ") + e.what());
    }
    if (!root["objects"] || !root["objects"].IsSequence()) throw InputError(path, "expected an 'objects:' list (a mesh manifest)");
    const fs::path dir = fs::absolute(path).parent_path();
    for (std::size_t i = 0; i < root["objects"].size(); ++i) {
      const YAML::Node n = root["objects"][i];
      const std::string at = path + ":objects[" + std::to_string(i) + "]";
      if (!n["file"]) throw InputError(at, "missing 'file'");
      ObjectSpec o;
      o.mesh = (dir / n["file"].as<std::string>()).string();
      o.id = n["id"] ? n["id"].as<std::string>() : fs::path(o.mesh).stem().string();
      o.cls = n["class"] ? n["class"].as<std::string>() : "unknown";
      o.up_axis = n["up_axis"] ? n["up_axis"].as<std::string>() : up_axis;
      o.source = source;
      o.size = size;
      o.scale = scale;
      out.push_back(o);
    }
  }
  std::vector<ObjectSpec> kept;
  std::map<std::string, int> count;
  for (const auto& o : out) {
    if (!only_class.empty() && o.cls != only_class && fs::is_regular_file(path)) continue;
    if (per_class > 0 && count[o.cls] >= per_class) continue;
    ++count[o.cls];
    kept.push_back(o);
  }
  return kept;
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
    << YAML::Value << s.trace;
  e << YAML::EndMap;
  std::ofstream(path) << e.c_str() << "\n";
}

// Builds the mission of a job: the base scene with the job's object as target.
MissionConfig missionOf(const YAML::Node& job, const std::string& job_path) {
  MissionConfig mc = MissionConfig::fromConfigDir(job["scene"].as<std::string>(), job["config_dir"].as<std::string>());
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
    const auto records = runner.run([&](const RoundRecord& r) {
      std::printf("[round %2d] robot %d %-22s robot points %6zu  team points %6zu  coverage %.3f  CD-l2 %.5f  flown %6.1f m  %6.0f ms\n",
                  r.round, r.robot, r.status.c_str(), r.robot_points, r.team.points_seen, r.team.coverage, r.team.cd_l2,
                  r.distance_flown, r.planning_ms);
      std::fflush(stdout);
      rounds << prefix << "," << r.robot << "," << r.round << "," << r.status << "," << r.robot_points << ","
             << r.team.points_seen << "," << r.team.cd_l2 << "," << r.team.coverage << "," << r.distance_flown << ","
             << r.planning_ms << "," << r.assignment_ms << "," << r.bytes_sent << "," << r.gain << "," << r.view_index
             << "," << r.subgraph_size << "\n";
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
    for (const auto& r : records) {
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
          << (type == "centralized_optimal" ? (optimal ? "1" : "0") : "") << "," << bytes_total << "," << wall << "\n";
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

std::string formatDuration(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

// Second line of a run.csv (the data row).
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

}  // namespace

int main(int argc, char** argv) {
  std::string experiment, out_dir, up_axis_cli, strategies_cli, teams_cli, seeds_cli, class_cli, only_cli;
  std::vector<std::string> objects_cli;
  int jobs_cli = 0, per_class_cli = -1;
  double size_cli = -1.0, scale_cli = -1.0;
  bool force = false, list_only = false, settings_trace = false, no_merge = false;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    const std::string a = p.flag();
    if (a == "--run-job") return runJob(p.value());
    if (a == "--experiment") experiment = p.value();
    else if (a == "--out") out_dir = p.value();
    else if (a == "--jobs") jobs_cli = p.intIn(1, 1024);
    else if (a == "--objects") objects_cli.push_back(p.value());
    else if (a == "--up-axis") up_axis_cli = p.value();
    else if (a == "--size") size_cli = p.doubleIn(0.0, 1e6);
    else if (a == "--scale") scale_cli = p.doubleIn(1e-12, 1e12);
    else if (a == "--per-class") per_class_cli = p.intIn(0, 1000000);
    else if (a == "--class") class_cli = p.value();
    else if (a == "--strategies") strategies_cli = p.value();
    else if (a == "--team-sizes") teams_cli = p.value();
    else if (a == "--seeds") seeds_cli = p.value();
    else if (a == "--force") force = true;
    else if (a == "--trace") settings_trace = true;
    else if (a == "--no-merge") no_merge = true;
    else if (a == "--only") only_cli = p.value();
    else if (a == "--list") list_only = true;
    else p.unknown();
  }
  if (experiment.empty()) experiment = std::string(MAPNBV_CONFIG_DIR) + "/benchmark.yaml";

  Settings settings;
  std::vector<ObjectSpec> objects;
  std::vector<StrategySpec> strategies;
  std::vector<int> team_sizes, seeds;
  int jobs = 2;
  YAML::Node resolved;
  try {
    ConfigReader r = ConfigReader::fromFile(experiment);
    r.get("title", &settings.title);
    std::string scene = "default_scene.yaml", config_dir = ".", model, output = "../results/benchmark";
    r.get("scene", &scene);
    r.get("config_dir", &config_dir);
    r.get("model", &model);
    r.get("output", &output);
    settings.scene = fs::weakly_canonical(r.resolvePath(scene)).string();
    settings.config_dir = fs::weakly_canonical(r.resolvePath(config_dir)).string();
    settings.model = model.empty() ? std::string(MAPNBV_DEFAULT_MODEL) : r.resolvePath(model);
    if (out_dir.empty()) out_dir = r.resolvePath(output);
    settings.trace = settings_trace;
    settings.motion_mode = "fly";
    r.get("motion_mode", &settings.motion_mode);
    r.checkOneOf("motion_mode", settings.motion_mode, {"fly", "teleport"});
    r.get("comm_range", &settings.comm_range);
    r.get("max_iterations", &settings.max_iterations);
    r.get("jobs", &jobs);
    if (jobs_cli > 0) jobs = jobs_cli;
    if (jobs < 1) usage("--jobs / jobs: expected >= 1");
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    settings.threads_per_job = std::max(1, static_cast<int>(cores) / jobs);

    if (!objects_cli.empty()) {
      for (const auto& o : objects_cli)
        for (auto& spec : readObjectSource(o, "--objects", up_axis_cli.empty() ? "z" : up_axis_cli,
                                           size_cli >= 0 ? size_cli : 20.0, scale_cli > 0 ? scale_cli : 1.0,
                                           per_class_cli, class_cli, ""))
          objects.push_back(spec);
      r.children("objects");  // replaced by the command line
    } else {
      for (ConfigReader& o : r.children("objects")) {
        std::string manifest, folder, up = "z", source, cls;
        double size = 20.0, scale = 1.0;
        int per_class = 0;
        o.get("manifest", &manifest);
        o.get("folder", &folder);
        o.get("up_axis", &up);
        o.get("size", &size);
        o.get("scale", &scale);
        o.get("per_class", &per_class);
        o.get("class", &cls);
        o.get("source", &source);
        o.rejectUnknownKeys();
        if (manifest.empty() == folder.empty()) o.fail("manifest", "give exactly one of 'manifest' or 'folder'");
        if (!up_axis_cli.empty()) up = up_axis_cli;
        if (size_cli >= 0) size = size_cli;
        if (scale_cli > 0) scale = scale_cli;
        o.checkNonNegative("size", size);
        o.checkPositive("scale", scale);
        if (per_class_cli >= 0) per_class = per_class_cli;
        if (!class_cli.empty()) cls = class_cli;
        const std::string path = o.resolvePath(manifest.empty() ? folder : manifest);
        for (auto& spec : readObjectSource(path, o.where(), up, size, scale, per_class, cls, source)) objects.push_back(spec);
      }
    }
    if (!only_cli.empty()) {
      const auto ids = splitList(only_cli);
      std::vector<ObjectSpec> kept;
      for (const auto& o : objects)
        if (std::find(ids.begin(), ids.end(), o.id) != ids.end()) kept.push_back(o);
      for (const auto& id : ids)
        if (std::none_of(kept.begin(), kept.end(), [&](const ObjectSpec& o) { return o.id == id; }))
          throw InputError("--only", "no object '" + id + "' in the experiment's objects");
      objects = kept;
    }
    if (objects.empty()) throw InputError(experiment + ":objects", "no objects selected");

    // Strategies: a list of maps (type + its keys); validated here so a typo fails before any run.
    const YAML::Node root = YAML::LoadFile(experiment);
    r.children("strategies");
    const std::set<std::string> wanted = [&] {
      const auto v = splitList(strategies_cli);
      return std::set<std::string>(v.begin(), v.end());
    }();
    if (root["strategies"] && root["strategies"].IsSequence()) {
      for (std::size_t i = 0; i < root["strategies"].size(); ++i) {
        YAML::Node n = YAML::Clone(root["strategies"][i]);
        const std::string where = experiment + ":strategies[" + std::to_string(i) + "]";
        if (!n.IsMap() || !n["type"]) throw InputError(where, "expected a map with 'type'");
        StrategySpec s;
        s.name = n["name"] ? n["name"].as<std::string>() : n["type"].as<std::string>();
        n.remove("name");
        s.node = n;
        YAML::Node check = YAML::Clone(n);
        check.remove("predictor");
        ConfigReader cr(check, where);
        TeamStrategyConfig tc;
        tc.readStrategyKeys(cr);
        cr.rejectUnknownKeys();
        if (wanted.empty() || wanted.count(s.name)) strategies.push_back(s);
      }
    }
    for (const auto& w : wanted) {  // names on the command line that the YAML does not define
      if (std::none_of(strategies.begin(), strategies.end(), [&](const StrategySpec& s) { return s.name == w; })) {
        const auto known = TeamStrategy::types();
        if (std::find(known.begin(), known.end(), w) == known.end()) usage("--strategies: unknown strategy '" + w + "'");
        StrategySpec s;
        s.name = w;
        s.node["type"] = w;
        strategies.push_back(s);
      }
    }
    if (strategies.empty()) throw InputError(experiment + ":strategies", "no strategies selected");
    std::vector<double> tv, sv;
    r.get("team_sizes", &tv);
    r.get("seeds", &sv);
    for (double t : tv) team_sizes.push_back(static_cast<int>(t));
    for (double s : sv) seeds.push_back(static_cast<int>(s));
    if (!teams_cli.empty()) {
      team_sizes.clear();
      for (const auto& t : splitList(teams_cli)) team_sizes.push_back(parseInt("--team-sizes", t));
    }
    if (!seeds_cli.empty()) {
      seeds.clear();
      for (const auto& s : splitList(seeds_cli)) seeds.push_back(parseInt("--seeds", s));
    }
    if (team_sizes.empty()) team_sizes = {2};
    if (seeds.empty()) seeds = {1};
    for (int t : team_sizes)
      if (t < 1 || t > 64) throw InputError("team_sizes", "expected team sizes between 1 and 64, got " + std::to_string(t));
    r.rejectUnknownKeys();
    resolved = root;
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_evaluate: %s\n", e.what());
    return 2;
  } catch (const YAML::Exception& e) {
    std::fprintf(stderr, "mapnbv_evaluate: %s: %s\n", experiment.c_str(), e.what());
    return 2;
  }

  std::vector<Job> all_jobs;
  for (const auto& o : objects)
    for (const auto& s : strategies)
      for (int t : team_sizes)
        for (int seed : seeds) {
          Job j{o, s, t, seed, ""};
          j.stem = jobStem(j);
          all_jobs.push_back(j);
        }
  std::printf("experiment %s: %zu objects x %zu strategies x %zu team sizes x %zu seeds = %zu missions, %d at a time -> %s\n",
              experiment.c_str(), objects.size(), strategies.size(), team_sizes.size(), seeds.size(), all_jobs.size(),
              jobs, out_dir.c_str());
  if (list_only) {
    for (const auto& j : all_jobs) std::printf("  %s  (%s)\n", j.stem.c_str(), j.object.mesh.c_str());
    return 0;
  }

  const fs::path out(out_dir);
  std::vector<const Job*> todo;
  int skipped = 0;
  for (const auto& j : all_jobs) {
    fs::create_directories((out / j.stem).parent_path());
    const bool traced = !settings.trace || fs::exists(out / (j.stem + ".trace") / "trace.yaml");
    if (!force && traced && fs::exists(out / (j.stem + ".run.csv"))) {
      ++skipped;
      continue;
    }
    writeJobFile(out / (j.stem + ".job.yaml"), j, settings);
    todo.push_back(&j);
  }
  if (skipped) std::printf("resuming: %d missions already done, %zu to run\n", skipped, todo.size());
  std::fflush(stdout);

  // Worker processes, `jobs` at a time.
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::map<pid_t, const Job*> running;
  std::vector<std::string> failures;
  std::size_t next = 0, done = 0;
  const auto start = std::chrono::steady_clock::now();
  double busy_s = 0.0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs) {
      const Job* j = todo[next++];
      const std::string job_file = (out / (j->stem + ".job.yaml")).string();
      const std::string log = (out / (j->stem + ".log")).string();
      const pid_t pid = fork();
      if (pid == 0) {
        std::FILE* f = std::freopen(log.c_str(), "w", stdout);
        if (f) dup2(fileno(stdout), fileno(stderr));
        setenv("OMP_NUM_THREADS", std::to_string(settings.threads_per_job).c_str(), 1);
        execl(self.c_str(), self.c_str(), "--run-job", job_file.c_str(), static_cast<char*>(nullptr));
        _exit(127);
      }
      if (pid < 0) {
        std::perror("fork");
        return 1;
      }
      running[pid] = j;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job* j = it->second;
    running.erase(it);
    ++done;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(out / (j->stem + ".run.csv"));
    std::string what;
    if (ok) {
      const auto f = splitCsv(readRunRow(out / (j->stem + ".run.csv")));
      // rounds, team_points_seen, cd_l2, coverage, distance_flown_total, ..., wall_s
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s rounds, %s points, CD-l2 %.5f, coverage %.3f, %.0f m, %.1f s", f[6].c_str(),
                    f[7].c_str(), std::atof(f[8].c_str()), std::atof(f[9].c_str()), std::atof(f[10].c_str()),
                    std::atof(f[16].c_str()));
      what = buf;
      busy_s += std::atof(f[16].c_str());
    } else {
      what = "FAILED (see " + (out / (j->stem + ".log")).string() + ")";
      failures.push_back(j->stem);
    }
    const double rate = elapsed / static_cast<double>(done);
    std::printf("[%4zu/%zu] %3.0f%%  %-28s %-20s n=%d seed %d: %s | elapsed %s, ETA %s\n", done + skipped,
                all_jobs.size(), 100.0 * (done + skipped) / all_jobs.size(), j->object.id.c_str(),
                j->strategy.name.c_str(), j->team_size, j->seed, what.c_str(), formatDuration(elapsed).c_str(),
                formatDuration(rate * (todo.size() - done)).c_str());
    std::fflush(stdout);
  }

  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (no_merge) {
    std::printf("done: %zu run in %s, %zu failed (tables not rewritten: --no-merge)\n", done,
                formatDuration(total).c_str(), failures.size());
    return failures.empty() ? 0 : 3;
  }
  // Merge every finished run of this experiment, in job order.
  std::ofstream rounds(out / "rounds.csv"), runs(out / "runs.csv");
  rounds << kRoundsHeader << "\n";
  runs << kRunsHeader << "\n";
  std::size_t merged = 0;
  for (const auto& j : all_jobs) {
    if (!fs::exists(out / (j.stem + ".run.csv"))) continue;
    runs << readRunRow(out / (j.stem + ".run.csv")) << "\n";
    std::ifstream in(out / (j.stem + ".rounds.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line))
      if (!line.empty()) rounds << line << "\n";
    ++merged;
  }
  {
    YAML::Node r = YAML::Clone(resolved);
    YAML::Node list;
    for (const auto& o : objects) {
      YAML::Node n;
      n["id"] = o.id;
      n["class"] = o.cls;
      n["source"] = o.source;
      n["mesh"] = o.mesh;
      n["up_axis"] = o.up_axis;
      n["size"] = o.size;
      n["scale"] = o.scale;
      list.push_back(n);
    }
    r["objects_resolved"] = list;
    YAML::Emitter e;
    e << r;
    std::ofstream(out / "experiment.yaml") << "# as run by mapnbv_evaluate (objects resolved)\n" << e.c_str() << "\n";
  }
  std::printf("done: %zu missions in the tables (%s), %zu run now in %s (%.0f CPU-process seconds), %zu failed\n", merged,
              (out / "runs.csv").string().c_str(), done, formatDuration(total).c_str(), busy_s, failures.size());
  for (const auto& f : failures) std::printf("  failed: %s (log: %s.log)\n", f.c_str(), (out / f).string().c_str());
  return failures.empty() ? 0 : 3;
}
