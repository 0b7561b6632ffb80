// Batch evaluator: runs headless missions over objects x strategies x team sizes x seeds, as fast
// as the CPU allows, and writes the benchmark tables that mapnbv_evaluation/make_report.py turns
// into REPORT.md.
//
//   mapnbv_evaluate --experiment config/benchmark.yaml [--out DIR] [--jobs N]
//       [--objects MANIFEST_OR_FOLDER]... [--up-axis z] [--size 20 | --size 0 --scale 0.01]
//       [--per-class N] [--class NAME]
//       [--strategies map_nbv,frontier] [--team-sizes 2,4,6] [--seeds 1,2] [--only OBJECT_ID,...]
//       [--trace] [--no-merge] [--force] [--list]
//       [--slurm [--slurm-arg OPT]... [--slurm-cpus N] [--slurm-wait]] [--merge-only]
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
// rounds.csv / runs.csv as they are (for a partial rerun of a larger experiment); --merge-only
// runs nothing and merges what is there. --slurm submits the missions to Slurm instead of
// running them here: one array task per mission (--jobs N: at most N at once; --slurm-cpus
// threads each; --slurm-arg passes an option to sbatch, e.g. --slurm-arg --partition=cpu) and a
// merge job after them (evaluate_slurm.h); --slurm-wait blocks until the merge has ended. Output folder:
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
#include "evaluate_job.h"
#include "evaluate_slurm.h"
#include "mapnbv/evaluation/mission_runner.h"
#include "mapnbv/evaluation/object_manifest.h"
#include "mapnbv/mapping/point_cloud_io.h"

using namespace mapnbv;
namespace fs = std::filesystem;
using namespace mapnbv::evaluate;

namespace {

const char* kUsage =
    "usage: mapnbv_evaluate [--experiment config/benchmark.yaml] [--out DIR] [--jobs N]\n"
    "  [--objects MANIFEST_OR_FOLDER]... [--up-axis z] [--size 20 | --size 0 --scale 0.01]\n"
    "  [--per-class N] [--class NAME] [--strategies map_nbv,frontier] [--team-sizes 2,4,6]\n"
    "  [--seeds 1,2] [--only OBJECT_ID,...] [--trace] [--no-merge] [--force] [--list]\n"
    "  [--slurm [--slurm-arg OPT]... [--slurm-cpus N] [--slurm-wait]] [--merge-only]\n"
    "Batch evaluator: missions over objects x strategies x team sizes x seeds, one worker process\n"
    "each (here, or with --slurm one Slurm array task each, then a merge job); resumable; writes\n"
    "rounds.csv, runs.csv and experiment.yaml (see tools/evaluate.cc).\n";

[[noreturn]] void usage(const std::string& message) {
  std::fprintf(stderr, "mapnbv_evaluate: %s\n%s", message.c_str(), kUsage);
  std::exit(2);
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

// Objects of one `objects:` entry (a manifest written by our data scripts, or a mesh folder),
// with the entry's size or scale, filtered by class and count per class.
std::vector<ObjectSpec> readObjectSource(const std::string& path, const std::string& where, const std::string& up_axis,
                                         double size, double scale, int per_class, const std::string& only_class,
                                         const std::string& source_name) {
  const bool folder = fs::is_directory(path);
  const std::string source = !source_name.empty() ? source_name
                             : folder             ? fs::path(path).filename().string()
                                                  : fs::path(path).parent_path().filename().string();
  std::vector<ObjectSpec> kept;
  std::map<std::string, int> count;
  for (const ManifestObject& m : readObjects(path, where, up_axis, folder ? only_class : "")) {
    if (!only_class.empty() && m.cls != only_class) continue;
    if (per_class > 0 && count[m.cls] >= per_class) continue;
    ++count[m.cls];
    ObjectSpec o;
    o.id = m.id;
    o.cls = m.cls;
    o.source = source;
    o.mesh = m.file;
    o.up_axis = m.up_axis;
    o.size = size;
    o.scale = scale;
    kept.push_back(o);
  }
  return kept;
}

// The commit column of a mission's results (its last field; "" when unreadable).
std::string runCsvCommit(const fs::path& run_csv) {
  const std::vector<std::string> fields = splitCsv(readRunRow(run_csv));
  return fields.size() > 1 ? fields.back() : std::string();
}

std::string formatDuration(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  else std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::string experiment, out_dir, up_axis_cli, strategies_cli, teams_cli, seeds_cli, class_cli, only_cli;
  std::vector<std::string> objects_cli;
  int jobs_cli = 0, per_class_cli = -1;
  double size_cli = -1.0, scale_cli = -1.0;
  bool force = false, list_only = false, settings_trace = false, no_merge = false, merge_only = false;
  SlurmOptions slurm;
  std::vector<std::string> merge_command;  // this command line for the Slurm merge job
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
    else if (a == "--merge-only") merge_only = true;
    else if (a == "--slurm") slurm.enabled = true;
    else if (a == "--slurm-arg") slurm.args.push_back(p.value());
    else if (a == "--slurm-cpus") slurm.cpus_per_task = p.intIn(1, 1024);
    else if (a == "--slurm-wait") slurm.wait = true;
    else p.unknown();
  }
  if (!slurm.enabled && (!slurm.args.empty() || slurm.wait || slurm.cpus_per_task != 1))
    usage("--slurm-arg, --slurm-cpus and --slurm-wait need --slurm");
  if (slurm.enabled && (merge_only || no_merge)) usage("--slurm submits a merge job itself: not with --merge-only or --no-merge");
  const std::string self = fs::read_symlink("/proc/self/exe").string();  // workers and the merge job run it
  if (slurm.enabled) {
    // The merge job repeats the selection without the Slurm options (and without --jobs / --force).
    merge_command.push_back(self);
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--slurm" || a == "--slurm-wait" || a == "--force") continue;
      if (a == "--slurm-arg" || a == "--slurm-cpus" || a == "--jobs") {
        ++i;
        continue;
      }
      merge_command.push_back(a);
      if ((a == "--experiment" || a == "--out" || a == "--objects") && i + 1 < argc)
        merge_command.push_back(fs::absolute(argv[++i]).string());  // the job may start elsewhere
    }
    merge_command.push_back("--merge-only");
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
    settings.commit = sourceCommit();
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
    settings.threads_per_job = slurm.enabled ? slurm.cpus_per_task : std::max(1, static_cast<int>(cores) / jobs);
    slurm.max_parallel = slurm.enabled ? jobs_cli : 0;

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
      const auto ids = cli::splitList(only_cli);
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
      const auto v = cli::splitList(strategies_cli);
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
        if (check["profile"]) {  // a profile of the config dir (e.g. paper): it must exist
          const std::string prof = check["profile"].as<std::string>();
          if (!fs::is_directory(fs::path(r.resolvePath(config_dir)) / "profiles" / prof))
            throw InputError(where + ":profile", "'" + prof + "' is not a profile of " + r.resolvePath(config_dir));
          check.remove("profile");
        }
        ConfigReader cr(check, where);
        double tau = 0.5;
        cr.get("tau", &tau);  // the novelty stop's, for this strategy
        cr.checkRange("tau", tau, 0.0, 1.0);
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
      for (const auto& t : cli::splitList(teams_cli)) team_sizes.push_back(parseInt("--team-sizes", t));
    }
    if (!seeds_cli.empty()) {
      seeds.clear();
      for (const auto& s : cli::splitList(seeds_cli)) seeds.push_back(parseInt("--seeds", s));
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

  const fs::path out = fs::absolute(out_dir);
  std::vector<const Job*> todo;
  std::vector<std::string> failures;
  int skipped = 0;
  std::map<std::string, int> resumed_by_other_commit;  // missions kept that another source tree made
  for (const auto& j : all_jobs) {
    fs::create_directories((out / j.stem).parent_path());
    const bool traced = !settings.trace || fs::exists(out / (j.stem + ".trace") / "trace.yaml");
    if ((!force || merge_only) && traced && fs::exists(out / (j.stem + ".run.csv"))) {
      ++skipped;
      const std::string made_by = runCsvCommit(out / (j.stem + ".run.csv"));
      if (made_by != settings.commit) ++resumed_by_other_commit[made_by.empty() ? "unknown" : made_by];
      continue;
    }
    if (merge_only) {  // nothing runs: a mission without results is missing from the tables
      failures.push_back(j.stem);
      continue;
    }
    writeJobFile(out / (j.stem + ".job.yaml"), j, settings);
    todo.push_back(&j);
  }
  if (skipped && !merge_only) std::printf("resuming: %d missions already done, %zu to run\n", skipped, todo.size());
  if (!resumed_by_other_commit.empty()) {
    // A folder left from older code is resumed as it is (merging runs of several commits is
    // legitimate), but silently mixing them is not: say which missions are not this source's.
    int n = 0;
    std::string which;
    for (const auto& [commit, count] : resumed_by_other_commit) {
      n += count;
      which += (which.empty() ? "" : ", ") + commit + " (" + std::to_string(count) + ")";
    }
    std::printf("warning: %d of the missions kept were made by other source trees than this one (%s): %s; "
                "--force runs them again\n",
                n, settings.commit.c_str(), which.c_str());
  }
  if (merge_only) std::printf("merge only: %d missions have results, %zu have none\n", skipped, failures.size());
  std::fflush(stdout);
  if (slurm.enabled && !todo.empty()) {
    std::vector<std::string> files;
    for (const Job* j : todo) files.push_back((out / (j->stem + ".job.yaml")).string());
    return submitToSlurm(out, files, self, merge_command, slurm);
  }

  // Worker processes, `jobs` at a time.
  std::map<pid_t, const Job*> running;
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
    r["commit"] = settings.commit;  // of this merge; runs.csv has each run's own
    YAML::Emitter e;
    e << r;
    std::ofstream(out / "experiment.yaml") << "# as run by mapnbv_evaluate (objects resolved)\n" << e.c_str() << "\n";
  }
  std::printf("done: %zu missions in the tables (%s), %zu run now in %s (%.0f CPU-process seconds), %zu failed\n", merged,
              (out / "runs.csv").string().c_str(), done, formatDuration(total).c_str(), busy_s, failures.size());
  for (const auto& f : failures)
    std::printf("  %s: %s (log: %s.log)\n", merge_only ? "no results" : "failed", f.c_str(), (out / f).string().c_str());
  return failures.empty() ? 0 : 3;
}
