// Benchmark (prints figures, asserts nothing): the centralized optimal assignment of n robots to
// k = 36 candidate views on a real instance (the default airliner, its full surface as the
// prediction, two captures observed), against sequential greedy and exhaustive enumeration
// (the paper's O(k^n) evaluation). Enumeration runs up to 4 robots and is extrapolated beyond
// from its time per assignment.
//   mapnbv_benchmark_assignment [--mesh FILE] [--points 16384] [--max-robots 8] [--threads 2]
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "benchmark_scene.h"
#include "mapnbv/common/command_line.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/planning/view_assignment.h"

using namespace mapnbv;

namespace {
const char* kUsage =
    "usage: mapnbv_benchmark_assignment [--mesh FILE] [--points 16384] [--max-robots 8] [--threads 2]\n"
    "The centralized optimal assignment against sequential greedy and enumeration (prints figures).\n";
}  // namespace

int main(int argc, char** argv) {
  std::string mesh_path = MAPNBV_DEFAULT_MESH;
  int points = 16384, max_robots = 8, threads = 2;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    if (p.flag() == "--mesh") mesh_path = p.value();
    else if (p.flag() == "--points") points = p.intIn(1, 10000000);
    else if (p.flag() == "--max-robots") max_robots = p.intIn(1, 64);
    else if (p.flag() == "--threads") threads = p.intIn(1, 256);
    else p.unknown();
  }
  omp_set_num_threads(threads);
  NbvPlannerConfig cfg;
  cfg.voxel_size = 0.2;
  cfg.visibility.point_spacing = 0.2;
  cfg.threads = threads;
  BenchmarkScene scene;
  makeBenchmarkScene(mesh_path, points, cfg, threads, &scene);
  const auto& views = scene.views;
  const NbvPlanner planner(cfg);
  const auto gains = planner.evaluateGains(views, scene.observed, scene.predicted, {});
  ViewAssignmentProblem base;
  std::size_t distinct = 0;
  base.candidate_voxels = candidateVoxelSets(gains, &distinct);
  std::printf("instance: %s at 20 m, %zu candidates, %zu predicted voxels not yet observed\n", mesh_path.c_str(),
              views.size(), distinct);
  std::printf("%-7s %12s %12s %10s %10s %14s %16s %9s\n", "robots", "greedy gain", "optimal gain", "greedy ms",
              "optimal ms", "B&B nodes", "enumeration ms", "speed-up");
  double per_leaf_ms = 0.0;
  for (int n = 2; n <= max_robots; ++n) {
    ViewAssignmentProblem p = base;
    // The team starts close together near candidate 0 (as the paper's missions).
    for (int r = 0; r < n; ++r) {
      const Eigen::Vector3d start = views[0].position + Eigen::Vector3d(0, 2.0 * r, 0);
      std::vector<double> row;
      for (const auto& v : views) row.push_back((v.position - start).norm());
      p.cost.push_back(row);
    }
    const ViewAssignment g = greedyAssignment(p);
    const ViewAssignment o = solveOptimalAssignment(p, 120.0);
    double enum_ms = 0.0;
    std::string how = "measured";
    const double leaves = std::pow(static_cast<double>(views.size()) + 1.0, n);
    if (n <= 4) {
      const ViewAssignment b = bruteForceAssignment(p);
      enum_ms = b.solve_ms;
      per_leaf_ms = enum_ms / leaves;
      if (b.joint_gain != o.joint_gain) std::printf("  (!) enumeration gain %zu differs\n", b.joint_gain);
    } else {
      enum_ms = per_leaf_ms * leaves;
      how = "extrapolated";
    }
    std::printf("%-7d %12zu %12zu %10.2f %10.2f %14llu %13.0f %s %8.0fx%s\n", n, g.joint_gain, o.joint_gain, g.solve_ms,
                o.solve_ms, static_cast<unsigned long long>(o.nodes_expanded), enum_ms,
                how == "measured" ? "(m)" : "(x)", enum_ms / std::max(o.solve_ms, 1e-3), o.optimal ? "" : "  (budget cut)");
    std::fflush(stdout);
  }
  std::printf("(m) measured, (x) extrapolated from the measured time per enumerated assignment\n");
  return 0;
}
