// Benchmark (prints figures, asserts nothing): one MAP-NBV planning step with k = 36 candidate
// views and a 16k-point predicted cloud, visibility by hidden point removal, z-buffer, surfels and
// voxel surfels (time, precision and recall per point and per voxel against exact ray casting of
// the mesh), and RRT-Connect time per query through an OctoMap of the object.
//   mapnbv_benchmark_planning [--mesh FILE] [--points 16384] [--runs 10] [--threads 2]
//                             [--hpr-exponent 1.5] [--zbuffer-scale 0.25] [--surfel-radius-scale 0.9]
//                             [--surfel-neighbours 6] [--surfel-own-surface 0,0.25]
//                             [--voxel-surfel-radius 1.0]
//                             [--truth-tolerance 0.05] [--methods hpr,zbuffer,surfels,voxel_surfels] [--camera-truth]
//                             [--explain]
// --explain: where each method errs: its false positives by how far in front of the point the
// mesh hides it, its misses by the angle between the view ray and the surface.
#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <numeric>
#include <string>
#include <unordered_set>
#include <vector>

#include "benchmark_scene.h"
#include "mapnbv/common/command_line.h"
#include "mapnbv/common/registry.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/mesh_io.h"
#include "mapnbv/sim/ray_caster.h"
#include "mapnbv/sim/surface_sampling.h"

using namespace mapnbv;

namespace {
const char* kUsage =
    "usage: mapnbv_benchmark_planning [--mesh FILE] [--points 16384] [--runs 10] [--threads 2]\n"
    "  [--hpr-exponent 1.5] [--zbuffer-scale 0.25] [--surfel-radius-scale 0.9] [--surfel-neighbours 6]\n"
    "  [--surfel-own-surface 0,0.25] [--voxel-surfel-radius 1.0]\n"
    "  [--truth-tolerance 0.05] [--methods hpr,zbuffer,surfels,voxel_surfels] [--explain] [--camera-truth]\n"
    "One MAP-NBV planning step: visibility by HPR, z-buffer, surfels and voxel surfels, RRT-Connect queries\n"
    "(prints figures).\n";
}  // namespace
using Clock = std::chrono::steady_clock;

static bool isRegistered(const std::string& type) {
  const auto known = Registry<VisibilityEstimator>::types();
  return std::find(known.begin(), known.end(), type) != known.end();
}

static double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }
static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int main(int argc, char** argv) {
  std::string mesh_path = MAPNBV_DEFAULT_MESH;
  int points = 16384, runs = 10, threads = 2;
  const VisibilityConfig defaults;
  double hpr_exponent = defaults.hpr_radius_exponent, zbuffer_scale = defaults.zbuffer_scale;
  double surfel_radius_scale = defaults.surfel_radius_scale;
  int surfel_neighbours = defaults.surfel_neighbours;
  double own_distance = defaults.surfel_own_surface_distance, own_height = defaults.surfel_own_surface_height;
  double voxel_surfel_radius = defaults.voxel_surfel_radius;
  std::vector<std::string> names = {"hpr", "zbuffer", "surfels", "voxel_surfels"};
  double truth_tolerance = 0.05;  // m: a point is visible when the mesh's first hit is this close to it
  // Also per voxel against what the camera's depth image of the mesh holds: a predicted voxel is
  // seen when a pixel's return falls in it (a voxel at a grazing angle covers less than a pixel
  // and is often missed by the camera, though a ray to its points reaches them).
  bool camera_truth = false;
  bool explain = false;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    if (p.flag() == "--mesh") mesh_path = p.value();
    else if (p.flag() == "--points") points = p.intIn(1, 10000000);
    else if (p.flag() == "--runs") runs = p.intIn(1, 100000);
    else if (p.flag() == "--threads") threads = p.intIn(1, 256);
    else if (p.flag() == "--hpr-exponent") hpr_exponent = p.doubleIn(0.0, 100.0);
    else if (p.flag() == "--zbuffer-scale") zbuffer_scale = p.doubleIn(1e-3, 100.0);
    else if (p.flag() == "--surfel-radius-scale") surfel_radius_scale = p.doubleIn(0.1, 4.0);
    else if (p.flag() == "--surfel-neighbours") surfel_neighbours = p.intIn(3, 32);
    else if (p.flag() == "--surfel-own-surface") {  // distance,height (x point spacing)
      const auto v = cli::splitList(p.value());
      char* end0 = nullptr;
      char* end1 = nullptr;
      if (v.size() == 2) {
        own_distance = std::strtod(v[0].c_str(), &end0);
        own_height = std::strtod(v[1].c_str(), &end1);
      }
      if (v.size() != 2 || *end0 != '\0' || *end1 != '\0' || own_distance < 0 || own_height < 0)
        p.fail("--surfel-own-surface: expected DISTANCE,HEIGHT (two numbers >= 0, x point spacing)");
    }
    else if (p.flag() == "--voxel-surfel-radius") voxel_surfel_radius = p.doubleIn(0.3, 3.0);
    else if (p.flag() == "--explain") explain = true;
    else if (p.flag() == "--truth-tolerance") truth_tolerance = p.doubleIn(0.0, 10.0);
    else if (p.flag() == "--camera-truth") camera_truth = true;
    else if (p.flag() == "--methods") {
      names = cli::splitList(p.value());
      for (const auto& n : names)
        if (!isRegistered(n)) p.fail("--methods: unknown visibility type " + n);
      if (names.empty()) p.fail("--methods: expected a comma-separated list of visibility types");
    }
    else p.unknown();
  }
  omp_set_num_threads(threads);
  NbvPlannerConfig cfg;
  cfg.voxel_size = 0.2;
  cfg.visibility.point_spacing = 0.2;
  cfg.threads = threads;
  cfg.visibility.hpr_radius_exponent = hpr_exponent;
  cfg.visibility.zbuffer_scale = zbuffer_scale;
  cfg.visibility.surfel_radius_scale = surfel_radius_scale;
  cfg.visibility.surfel_neighbours = surfel_neighbours;
  cfg.visibility.surfel_own_surface_distance = own_distance;
  cfg.visibility.surfel_own_surface_height = own_height;
  cfg.visibility.voxel_surfel_radius = voxel_surfel_radius;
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

  // Visibility of every predicted point from every candidate: time, and agreement with the first method.
  const int num_methods = static_cast<int>(names.size());
  std::vector<std::vector<std::vector<int>>> visible(num_methods);
  std::vector<double> vis_ms(num_methods);
  std::vector<Transform> poses;
  for (const auto& v : views) {
    Transform T = v.pose();
    T.linear() = T.linear() * opticalToBodyRotation();
    poses.push_back(T);
  }
  std::vector<int> all(predicted.size());
  std::iota(all.begin(), all.end(), 0);
  for (int m = 0; m < num_methods; ++m) {
    VisibilityConfig vc = cfg.visibility;
    vc.type = names[m];
    auto est = VisibilityEstimator::create(vc);
    std::vector<double> t;
    for (int r = 0; r < runs; ++r) {
      const auto t0 = Clock::now();
      visible[m] = est->visibleTargets(predicted, all, cam, poses, threads);
      t.push_back(ms(t0, Clock::now()));
    }
    vis_ms[m] = median(t);
  }
  // Reference: exact visibility of each predicted (surface) point by ray casting the mesh. Per
  // point, and per voxel (what the information gain counts: a voxel is seen when any of its
  // points is).
  std::vector<double> precision(num_methods, 0.0), recall(num_methods, 0.0), dice(num_methods, 0.0);
  std::vector<double> voxel_precision(num_methods, 0.0), voxel_recall(num_methods, 0.0);
  std::vector<double> camera_precision(num_methods, 0.0), camera_recall(num_methods, 0.0);
  double point_truth_voxels_imaged = 0.0;  // share of the ray truth's voxels the camera images
  const VoxelCloud grid(cfg.voxel_size);
  std::vector<VoxelKey> key_of(predicted.size());
  for (std::size_t i = 0; i < predicted.size(); ++i) key_of[i] = grid.keyOf(predicted[i]);
  auto voxels = [&](const std::vector<int>& pts) {
    std::unordered_set<VoxelKey, VoxelKeyHash> out;
    for (int i : pts) out.insert(key_of[i]);
    return out;
  };
  const auto predicted_voxels = camera_truth ? voxels(all) : std::unordered_set<VoxelKey, VoxelKeyHash>{};
  std::vector<std::array<long, 5>> false_by_gap(num_methods, std::array<long, 5>{}),
      missed_by_angle(num_methods, std::array<long, 5>{});
  auto ratio = [](std::size_t num, std::size_t den) { return den == 0 ? 1.0 : static_cast<double>(num) / den; };
  for (size_t k = 0; k < views.size(); ++k) {
    const Transform& T = poses[k];
    const std::vector<int> in_view = pointsInView(predicted, cam, T);
    std::vector<Eigen::Vector3f> origins(in_view.size(), T.translation().cast<float>()), dirs;
    for (int i : in_view) dirs.push_back(predicted[i] - T.translation().cast<float>());
    std::vector<RayHit> hits;
    rc.castRays(origins, dirs, 2.f, &hits);
    std::vector<int> truth;
    for (size_t j = 0; j < in_view.size(); ++j)
      if (hits[j].distance >= 1.f - truth_tolerance / dirs[j].norm()) truth.push_back(in_view[j]);  // first hit is the point
    const auto truth_voxels = voxels(truth);
    std::unordered_set<VoxelKey, VoxelKeyHash> imaged;  // predicted voxels the depth image has a return in
    if (camera_truth) {
      DepthImage depth;
      rc.render(cam, T, &depth, nullptr, threads);
      for (int v = 0; v < depth.height; ++v)
        for (int u = 0; u < depth.width; ++u) {
          const float z = depth.at(u, v);
          if (!std::isfinite(z)) continue;
          const Point p = (T * (cam.pixelRay(u, v) * z).cast<double>()).cast<float>();
          const VoxelKey key = grid.keyOf(p);
          if (predicted_voxels.count(key)) imaged.insert(key);
        }
      std::size_t both = 0;
      for (const auto& key : truth_voxels) both += imaged.count(key);
      point_truth_voxels_imaged += ratio(both, truth_voxels.size());
    }
    if (explain) {
      std::vector<float> gap(predicted.size(), -1.f), angle(predicted.size(), -1.f);
      for (size_t j = 0; j < in_view.size(); ++j) {
        const float len = dirs[j].norm();
        gap[in_view[j]] = std::isfinite(hits[j].distance) ? len * (1.f - hits[j].distance) : -1.f;
        if (hits[j].normal.squaredNorm() > 0.f)
          angle[in_view[j]] = static_cast<float>(
              90.0 - std::acos(std::min(1.f, std::fabs(hits[j].normal.normalized().dot(dirs[j] / len)))) * 180.0 / M_PI);
      }
      for (int m = 0; m < num_methods; ++m) {
        for (int i : visible[m][k])
          if (!std::binary_search(truth.begin(), truth.end(), i)) {
            const float g = gap[i];
            ++false_by_gap[m][g < 0.f ? 4 : g < 0.2f ? 0 : g < 0.5f ? 1 : g < 2.f ? 2 : 3];
          }
        for (int i : truth)
          if (!std::binary_search(visible[m][k].begin(), visible[m][k].end(), i)) {
            const float a = angle[i];
            ++missed_by_angle[m][a < 0.f ? 4 : a < 10.f ? 0 : a < 20.f ? 1 : a < 45.f ? 2 : 3];
          }
      }
    }
    for (int m = 0; m < num_methods; ++m) {
      const auto seen_voxels = voxels(visible[m][k]);
      std::size_t both_voxels = 0;
      for (const auto& key : seen_voxels) both_voxels += truth_voxels.count(key);
      voxel_precision[m] += ratio(both_voxels, seen_voxels.size());
      voxel_recall[m] += ratio(both_voxels, truth_voxels.size());
      if (camera_truth) {
        std::size_t both_imaged = 0;
        for (const auto& key : seen_voxels) both_imaged += imaged.count(key);
        camera_precision[m] += ratio(both_imaged, seen_voxels.size());
        camera_recall[m] += ratio(both_imaged, imaged.size());
      }
      std::vector<int> inter, agree;
      std::set_intersection(visible[m][k].begin(), visible[m][k].end(), truth.begin(), truth.end(), std::back_inserter(inter));
      precision[m] += visible[m][k].empty() ? 1.0 : static_cast<double>(inter.size()) / visible[m][k].size();
      recall[m] += truth.empty() ? 1.0 : static_cast<double>(inter.size()) / truth.size();
      std::set_intersection(visible[m][k].begin(), visible[m][k].end(), visible[0][k].begin(), visible[0][k].end(),
                            std::back_inserter(agree));
      const double both = visible[m][k].size() + visible[0][k].size();
      dice[m] += both > 0 ? 2.0 * agree.size() / both : 1.0;
    }
  }
  std::printf("visibility of %zu candidates x %zu points (median of %d runs; precision and recall against exact ray\n"
              "casting of the mesh, first hit within %.2f m of the point, mean over candidates; Dice: agreement with %s):\n",
              views.size(), predicted.size(), runs, truth_tolerance, names[0].c_str());
  for (int m = 0; m < num_methods; ++m)
    std::printf("  %-13s %7.1f ms  precision %.3f  recall %.3f  Dice %.3f | per voxel: precision %.3f  recall %.3f\n",
                names[m].c_str(), vis_ms[m], precision[m] / views.size(), recall[m] / views.size(),
                dice[m] / views.size(), voxel_precision[m] / views.size(), voxel_recall[m] / views.size());

  if (camera_truth) {
    std::printf("per voxel against the depth image of the mesh (%d x %d pixels; a predicted voxel is seen when a return\n"
                "falls in it; it images %.3f of the voxels the rays to the points reach):\n",
                cam.width(), cam.height(), point_truth_voxels_imaged / views.size());
    for (int m = 0; m < num_methods; ++m)
      std::printf("  %-13s precision %.3f  recall %.3f\n", names[m].c_str(), camera_precision[m] / views.size(),
                  camera_recall[m] / views.size());
  }
  if (explain) {
    std::printf("where they err (all candidates): false positives by how far in front of the point the mesh hides\n"
                "it (< 0.2 m, 0.2-0.5, 0.5-2, > 2, nothing hit), misses by the view ray's angle to the surface (< 10 deg,\n"
                "10-20, 20-45, > 45, unknown):\n");
    for (int m = 0; m < num_methods; ++m) {
      const auto& f = false_by_gap[m];
      const auto& a = missed_by_angle[m];
      std::printf("  %-13s false %ld / %ld / %ld / %ld / %ld   missed %ld / %ld / %ld / %ld / %ld\n", names[m].c_str(),
                  f[0], f[1], f[2], f[3], f[4], a[0], a[1], a[2], a[3], a[4]);
    }
  }

  // Full planning step per robot (gains + selection) with Euclidean and path distances.
  for (const std::string& vis : names)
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
