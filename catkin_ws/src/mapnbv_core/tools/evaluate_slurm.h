#pragma once
// The batch evaluator's missions as Slurm job arrays (mapnbv_evaluate --slurm): one array task
// per mission, each the same worker as the local runs (this binary with --run-job FILE, its
// results and log next to the job file), then one merge job that runs after every task has
// ended (afterany) and writes the tables (mapnbv_evaluate ... --merge-only). Resume and result
// files are those of local runs: submitting again runs only the missions without results.
#include <filesystem>
#include <string>
#include <vector>

namespace mapnbv {
namespace evaluate {

struct SlurmOptions {
  bool enabled = false;
  std::string sbatch = "sbatch";     // the submit command (PATH lookup)
  std::vector<std::string> args;     // extra sbatch options for every job (--slurm-arg, e.g. --partition=x)
  int cpus_per_task = 1;             // each mission's threads
  int max_parallel = 0;              // > 0: at most this many tasks at once (array's %N)
  int max_array_size = 1000;         // tasks per array job (Slurm's MaxArraySize is 1001 by default)
  bool wait = false;                 // block until the merge job has ended; its exit status
};

// Writes out/slurm/{jobs_K.txt, array_K.sh, merge.sh} and submits them. `job_files`: the
// missions to run; `merge_command`: the command line (argv) of the merge job. Prints the job
// ids. Returns 0 once submitted (with `wait`: the merge job's status), 1 if sbatch failed.
int submitToSlurm(const std::filesystem::path& out, const std::vector<std::string>& job_files, const std::string& self,
                  const std::vector<std::string>& merge_command, const SlurmOptions& options);

// `s` quoted for a POSIX shell.
std::string shellQuote(const std::string& s);

}  // namespace evaluate
}  // namespace mapnbv
