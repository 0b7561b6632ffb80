#pragma once
// Jobs of the batch evaluator (tools/evaluate.cc): one mission each, run by a worker process
// (this binary with --run-job FILE), its results written next to the job file.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace mapnbv {
namespace evaluate {

extern const char* kRoundsHeader;
extern const char* kRunsHeader;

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
  std::string scene, config_dir, model, motion_mode, title, commit;
  double comm_range = 0.0;
  int max_iterations = -1;
  int threads_per_job = 1;
  bool trace = false;
};

std::string csvField(const std::string& s);
std::string jobStem(const Job& j);
void writeJobFile(const std::filesystem::path& path, const Job& j, const Settings& s);
// The commit of the source tree the results come from ("+dirty" with uncommitted changes).
std::string sourceCommit();
// Worker: one mission; exit status 0 when its results are written.
int runJob(const std::string& job_path);
std::string readRunRow(const std::filesystem::path& p);
std::vector<std::string> splitCsv(const std::string& row);

}  // namespace evaluate
}  // namespace mapnbv
