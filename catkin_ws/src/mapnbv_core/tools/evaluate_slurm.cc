#include "evaluate_slurm.h"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>

namespace fs = std::filesystem;

namespace mapnbv {
namespace evaluate {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

namespace {

// Runs a shell command line; its stdout (trimmed) in *out; the exit status.
int capture(const std::string& command, std::string* out) {
  out->clear();
  std::FILE* p = popen(command.c_str(), "r");
  if (!p) return 127;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) *out += buf;
  const int status = pclose(p);
  while (!out->empty() && (out->back() == '\n' || out->back() == ' ')) out->pop_back();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::string sbatchLine(const SlurmOptions& o) {
  std::string s = shellQuote(o.sbatch) + " --parsable";
  for (const auto& a : o.args) s += " " + shellQuote(a);
  return s;
}

void writeExecutable(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  fs::permissions(p, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                         fs::perms::others_exec);
}

}  // namespace

int submitToSlurm(const fs::path& out, const std::vector<std::string>& job_files, const std::string& self,
                  const std::vector<std::string>& merge_command, const SlurmOptions& o) {
  const fs::path dir = out / "slurm";
  fs::create_directories(dir);
  std::vector<std::string> ids;
  for (std::size_t first = 0, k = 0; first < job_files.size(); first += o.max_array_size, ++k) {
    const std::size_t n = std::min<std::size_t>(o.max_array_size, job_files.size() - first);
    const fs::path list = dir / ("jobs_" + std::to_string(k) + ".txt");
    {
      std::ofstream f(list);
      for (std::size_t i = 0; i < n; ++i) f << job_files[first + i] << "\n";
    }
    // Task i runs line i+1 of the list; its log is the mission's, as with local workers.
    std::string array = "0-" + std::to_string(n - 1);
    if (o.max_parallel > 0) array += "%" + std::to_string(o.max_parallel);
    const fs::path script = dir / ("array_" + std::to_string(k) + ".sh");
    writeExecutable(script,
                    "#!/bin/bash\n"
                    "#SBATCH --job-name=mapnbv_missions\n"
                    "#SBATCH --array=" + array + "\n"
                    "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n"
                    "#SBATCH --output=" + (dir / "array_%A_%a.out").string() + "\n"
                    "# One mission of mapnbv_evaluate per array task (written by mapnbv_evaluate --slurm).\n"
                    "job=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " + shellQuote(list.string()) + ")\n"
                    "export OMP_NUM_THREADS=" + std::to_string(o.cpus_per_task) + "\n"
                    "exec " + shellQuote(self) + " --run-job \"$job\" > \"${job%.job.yaml}.log\" 2>&1\n");
    std::string id;
    const int rc = capture(sbatchLine(o) + " " + shellQuote(script.string()), &id);
    if (rc != 0 || id.empty()) {
      std::fprintf(stderr, "mapnbv_evaluate: --slurm: '%s %s' failed (exit status %d)%s\n", o.sbatch.c_str(),
                   script.c_str(), rc, rc == 127 ? ": is Slurm's sbatch installed (slurm-client) and on PATH?" : "");
      return 1;
    }
    id = id.substr(0, id.find(';'));  // "id;cluster" on multi-cluster setups
    ids.push_back(id);
    std::printf("slurm: array job %s: %zu missions (%s)\n", id.c_str(), n, script.c_str());
  }
  std::string merge = "#!/bin/bash\n#SBATCH --job-name=mapnbv_merge\n#SBATCH --output=" + (dir / "merge_%j.out").string() +
                      "\n# Merges the missions' results into the tables once every array task has ended.\nexec";
  for (const auto& a : merge_command) merge += " " + shellQuote(a);
  writeExecutable(dir / "merge.sh", merge + "\n");
  std::string after;
  for (const auto& id : ids) after += ":" + id;
  std::string line = sbatchLine(o) + (o.wait ? " --wait" : "");
  if (!after.empty()) line += " --dependency=afterany" + after;
  line += " " + shellQuote((dir / "merge.sh").string());
  std::string id;
  std::fflush(stdout);  // the array lines show before a --slurm-wait blocks
  const int rc = capture(line, &id);
  if (id.empty()) {
    std::fprintf(stderr, "mapnbv_evaluate: --slurm: submitting the merge job failed (exit status %d)\n", rc);
    return 1;
  }
  std::printf("slurm: merge job %s after %s; tables in %s (logs in %s)\n", id.c_str(),
              ids.empty() ? "nothing" : ("array job(s)" + after).c_str(), out.c_str(), dir.c_str());
  if (o.wait) std::printf("slurm: merge job %s ended with exit status %d\n", id.c_str(), rc);
  return o.wait ? rc : 0;
}

}  // namespace evaluate
}  // namespace mapnbv
