// Benchmark (prints figures, asserts nothing): one MAP-NBV planning step with k = 36 candidate
// views and a 16k-point predicted cloud, hidden point removal vs z-buffer visibility (time and
// how often they agree), and RRT-Connect time per query through an OctoMap of the object.
//   mapnbv_benchmark_planning [--mesh FILE] [--points 16384] [--runs 10] [--threads 2]
//                             [--hpr-exponent 1.5] [--zbuffer-scale 0.25]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include "benchmark_scene.h"
#include "mapnbv/common/command_line.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/mesh_io.h"
#include "mapnbv/sim/ray_caster.h"
#include "mapnbv/sim/surface_sampling.h"

using namespace mapnbv;

namespace {
const char* kUsage =
    "usage: mapnbv_benchmark_planning [--mesh FILE] [--points 16384] [--runs 10] [--threads 2]\n"
    "  [--hpr-exponent 1.5] [--zbuffer-scale 0.25]\n"
    "One MAP-NBV planning step: visibility by HPR and z-buffer, RRT-Connect queries (prints figures).\n";
}  // namespace
using Clock = std::chrono::steady_clock;

static double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }
static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int main(int argc, char** argv) {
  std::string mesh_path = MAPNBV_DEFAULT_MESH;
  int points = 16384, runs = 10, threads = 2;
  double hpr_exponent = VisibilityConfig{}.hpr_radius_exponent, zbuffer_scale = VisibilityConfig{}.zbuffer_scale;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    if (p.flag() == "--mesh") mesh_path = p.value();
    else if (p.flag() == "--points") points = p.intIn(1, 10000000);
    else if (p.flag() == "--runs") runs = p.intIn(1, 100000);
    else if (p.flag() == "--threads") threads = p.intIn(1, 256);
    else if (p.flag() == "--hpr-exponent") hpr_exponent = p.doubleIn(0.0, 100.0);
    else if (p.flag() == "--zbuffer-scale") zbuffer_scale = p.doubleIn(1e-3, 100.0);
    else p.unknown();
  }
  omp_set_num_threads(threads);
  NbvPlannerConfig cfg;
  cfg.voxel_size = 0.2;
  cfg.visibility.point_spacing = 0.2;
  cfg.threads = threads;
  cfg.visibility.hpr_radius_exponent = hpr_exponent;
  cfg.visibility.zbuffer_scale = zbuffer_scale;
  const CameraModel cam = CameraModel::fromConfig(cfg.camera);
  BenchmarkScene scene;
  makeBenchmarkScene(mesh_path, points, cfg, threads, &scene);
  const RayCaster& rc = scene.ray_caster;
  const PointCloud& predicted = scene.predicted;
  const PointCloud& observed = scene.observed;
  const auto& views = scene.views;
  const SceneOccupancy& occ = scene.occupancy;
  std::printf("scene: %s at 20 m, %zu predicted points, %zu observed voxels, %zu candidates, %d threads\n",
              mesh_path.c_str(), predicted.size(), observed.size(), views.size(), threads);

  // Visibility: time per candidate set and agreement between the two methods.
  std::vector<std::vector<int>> visible[2];
  const char* names[2] = {"hpr", "zbuffer"};
  double vis_ms[2];
  for (int m = 0; m < 2; ++m) {
    VisibilityConfig vc = cfg.visibility;
    vc.type = names[m];
    auto est = VisibilityEstimator::create(vc);
    std::vector<double> t;
    for (int r = 0; r < runs; ++r) {
      visible[m].assign(views.size(), {});
      const auto t0 = Clock::now();
#pragma omp parallel for schedule(dynamic, 1)
      for (int k = 0; k < static_cast<int>(views.size()); ++k) {
        Transform T = views[k].pose();
        T.linear() = T.linear() * opticalToBodyRotation();
        visible[m][k] = est->visible(predicted, cam, T);
      }
      t.push_back(ms(t0, Clock::now()));
    }
    vis_ms[m] = median(t);
  }
  double dice_sum = 0.0, dice_min = 1.0;
  for (size_t k = 0; k < views.size(); ++k) {
    std::vector<int> inter;
    std::set_intersection(visible[0][k].begin(), visible[0][k].end(), visible[1][k].begin(), visible[1][k].end(),
                          std::back_inserter(inter));
    const double n = visible[0][k].size() + visible[1][k].size();
    const double dice = n > 0 ? 2.0 * inter.size() / n : 1.0;
    dice_sum += dice;
    dice_min = std::min(dice_min, dice);
  }
  std::printf("visibility of %zu candidates: hpr median %.1f ms, zbuffer median %.1f ms\n", views.size(), vis_ms[0], vis_ms[1]);
  // Reference: exact visibility of each predicted (surface) point by ray casting the mesh.
  double precision[2] = {0, 0}, recall[2] = {0, 0};
  for (size_t k = 0; k < views.size(); ++k) {
    Transform T = views[k].pose();
    T.linear() = T.linear() * opticalToBodyRotation();
    const std::vector<int> in_view = pointsInView(predicted, cam, T);
    std::vector<Eigen::Vector3f> origins(in_view.size(), T.translation().cast<float>()), dirs;
    for (int i : in_view) dirs.push_back(predicted[i] - T.translation().cast<float>());
    std::vector<RayHit> hits;
    rc.castRays(origins, dirs, 2.f, &hits);
    std::vector<int> truth;
    for (size_t j = 0; j < in_view.size(); ++j)
      if (hits[j].distance >= 1.f - 0.05f / dirs[j].norm()) truth.push_back(in_view[j]);  // first hit is the point
    for (int m = 0; m < 2; ++m) {
      std::vector<int> inter;
      std::set_intersection(visible[m][k].begin(), visible[m][k].end(), truth.begin(), truth.end(), std::back_inserter(inter));
      precision[m] += visible[m][k].empty() ? 1.0 : static_cast<double>(inter.size()) / visible[m][k].size();
      recall[m] += truth.empty() ? 1.0 : static_cast<double>(inter.size()) / truth.size();
    }
  }
  for (int m = 0; m < 2; ++m)
    std::printf("  %-8s vs exact ray casting: precision %.3f, recall %.3f (mean over candidates)\n", names[m],
                precision[m] / views.size(), recall[m] / views.size());
  std::printf("agreement (Dice of visible sets per candidate): mean %.3f, min %.3f\n", dice_sum / views.size(), dice_min);

  // Full planning step per robot (gains + selection) with Euclidean and path distances.
  for (const std::string vis : {"hpr", "zbuffer"})
    for (const std::string dist : {"euclidean", "path"}) {
      NbvPlannerConfig c = cfg;
      c.visibility.type = vis;
      c.distance = dist;
      NbvPlanner planner(c);
      std::vector<double> t;
      int planned = 0;
      for (int r = 0; r < runs; ++r) {
        const NbvDecision d = planner.decide(views[0].pose(), observed, predicted, &occ, {});
        t.push_back(d.planning_ms);
        planned = d.paths_planned;
      }
      std::printf("planning step (%s, %s): median %.1f ms over %d runs, %d paths planned (target <= 50 ms)\n",
                  vis.c_str(), dist.c_str(), median(t), runs, planned);
    }

  // RRT-Connect per query: from view 0 to every other candidate.
  Eigen::AlignedBox3d box;
  for (const auto& p : predicted) box.extend(p.cast<double>());
  PathPlanner pp(occ, box, cfg.path);
  std::vector<double> t_all, t_rrt;
  int infeasible = 0, straight = 0;
  for (size_t k = 1; k < views.size(); ++k) {
    const auto t0 = Clock::now();
    const bool direct = pp.segmentFree(views[0].position, views[k].position);
    const auto path = pp.plan(views[0].position, views[k].position);
    const double dt = ms(t0, Clock::now());
    t_all.push_back(dt);
    if (!path) ++infeasible;
    else if (direct) ++straight;
    else t_rrt.push_back(dt);
  }
  std::printf("path queries: %zu, median %.2f ms; %d straight, %zu needed RRT-Connect (median %.1f ms), %d infeasible\n",
              t_all.size(), median(t_all), straight, t_rrt.size(), median(t_rrt), infeasible);
  return 0;
}
