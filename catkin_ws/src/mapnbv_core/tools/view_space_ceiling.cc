// Oracle ceiling of a view space (prints figures, asserts nothing): with the ground truth as the
// prediction, the coverage that all candidate views together can reach (exact ray casting, the
// same coverage threshold as the evaluation), and the greedy cover curve: the coverage after the
// best 1, 2, 4, ... views. No strategy on that view space can do better.
//   mapnbv_view_space_ceiling [--scene config/default_scene.yaml] [--mesh FILE --up-axis z --size 20]
//       [--view-spaces paper,pitched,pitched_cap,ellipse_cap,pitched_cap_or_contour,frontier_sphere,frontier_sphere_pitched]
//       [--csv OUT.csv]
// View spaces: the candidate view spaces by `candidates.type` (candidate_views.h), and the
// frontier baseline's view spheres: `frontier_sphere` (its defaults: yaw-only rings at -15, 0 and
// 15 degrees) and `frontier_sphere_pitched` (pitched to the centre, rings at -15, 0, 15, 45 and
// 70 degrees, as config/benchmark_view_spaces.yaml). Views and renders use the scene's camera
// (range, field of view, pitch) and its obstacles occlude. The rings keep within the camera's
// reach as the planner's do (within_range_of_range and contour_beyond_range of
// config/planner.yaml); the other keys are the view space's own defaults.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "mapnbv/common/command_line.h"
#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/evaluation/mission_runner.h"
#include "mapnbv/planning/frontier.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/simulator.h"

using namespace mapnbv;

namespace {
const char* kUsage =
    "usage: mapnbv_view_space_ceiling [--scene config/default_scene.yaml] [--mesh FILE --up-axis z --size 20]\n"
    "  [--view-spaces paper,pitched,pitched_cap,ellipse_cap,pitched_cap_or_contour,frontier_sphere,frontier_sphere_pitched]\n"
    "  [--csv OUT.csv]\n"
    "The coverage all candidate views of a view space can reach with the ground truth as prediction,\n"
    "and the greedy cover curve (prints figures).\n";

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, ','))
    if (!x.empty()) out.push_back(x);
  return out;
}

// Ground-truth samples within `radius` of any point of `cloud` (hash grid of cell = radius).
std::vector<int> covered(const PointCloud& gt, const PointCloud& cloud, double radius) {
  std::unordered_map<VoxelKey, std::vector<int>, VoxelKeyHash> grid;
  auto key = [&](const Point& p) {
    return VoxelKey(static_cast<int>(std::floor(p.x() / radius)), static_cast<int>(std::floor(p.y() / radius)),
                    static_cast<int>(std::floor(p.z() / radius)));
  };
  for (size_t i = 0; i < cloud.size(); ++i) grid[key(cloud[i])].push_back(static_cast<int>(i));
  std::vector<int> out;
  const double r2 = radius * radius;
  for (size_t g = 0; g < gt.size(); ++g) {
    const VoxelKey k = key(gt[g]);
    bool hit = false;
    for (int dx = -1; dx <= 1 && !hit; ++dx)
      for (int dy = -1; dy <= 1 && !hit; ++dy)
        for (int dz = -1; dz <= 1 && !hit; ++dz) {
          auto it = grid.find(k + VoxelKey(dx, dy, dz));
          if (it == grid.end()) continue;
          for (int i : it->second)
            if ((cloud[i] - gt[g]).squaredNorm() <= r2) {
              hit = true;
              break;
            }
        }
    if (hit) out.push_back(static_cast<int>(g));
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  std::string scene = MAPNBV_CONFIG_DIR "/default_scene.yaml", mesh, up_axis, spaces = "paper,pitched,pitched_cap,ellipse_cap,pitched_cap_or_contour,frontier_sphere,frontier_sphere_pitched", csv_path;
  double size = -1.0;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    const std::string& a = p.flag();
    if (a == "--scene") scene = p.value();
    else if (a == "--mesh") mesh = p.value();
    else if (a == "--up-axis") up_axis = p.value();
    else if (a == "--size") size = p.doubleIn(0.0, 1e6);
    else if (a == "--view-spaces") spaces = p.value();
    else if (a == "--csv") csv_path = p.value();
    else p.unknown();
  }
  try {
    SimulatorConfig sc = SimulatorConfig::fromFile(scene);
    if (!mesh.empty()) sc.scene.target.mesh = mesh;
    if (!up_axis.empty()) sc.scene.target.placement.up_axis = up_axis;
    if (size > 0) sc.scene.target.placement.size = size;
    const CandidateViewConfig planner_views = MissionConfig::fromConfigDir(scene, MAPNBV_CONFIG_DIR).strategy.planner.candidates;
    const Simulator sim(sc);
    const PointCloud& gt = sim.scene().groundTruth();
    const double object_size = sim.scene().targetSize();
    const double radius = 0.02 * object_size;  // the evaluation's coverage threshold
    const CameraModel cam = CameraModel::fromConfig(sc.camera);
    NbvPlannerConfig pc;
    pc.camera = sc.camera;
    pc.camera_pitch = sc.camera_pitch;
    const NbvPlanner planner(pc);
    std::ofstream csv;
    if (!csv_path.empty()) {
      csv.open(csv_path);
      csv << "mesh,view_space,views,ceiling,greedy_views,greedy_coverage\n";
    }
    std::printf("%s: %zu ground-truth samples, coverage within %.2f m\n", sc.scene.target.mesh.c_str(), gt.size(), radius);
    std::printf("%-24s %6s %8s   greedy cover: coverage after the best k views\n", "view space", "views", "ceiling");
    for (const auto& type : split(spaces)) {
      std::vector<CandidateView> views;
      if (type == "frontier_sphere" || type == "frontier_sphere_pitched") {
        FrontierConfig fc;
        fc.ground_height = sc.scene.ground_plane.height;
        fc.min_height = sc.scene.ground_plane.enabled ? 0.5 : 0.0;
        if (!sc.scene.ground_plane.enabled) fc.ground_height = -1e9;
        if (type == "frontier_sphere_pitched") {
          fc.pitch_to_centre = true;
          fc.elevations_deg = {-15.0, 0.0, 15.0, 45.0, 70.0};
        }
        views = frontierCandidateViews(gt, fc);
      } else {
        const auto known = viewSpaceTypes();
        if (std::find(known.begin(), known.end(), type) == known.end())
          throw InputError("--view-spaces", "unknown view space '" + type +
                                                "' (known: the candidates types, frontier_sphere, frontier_sphere_pitched)");
        CandidateViewConfig vc;
        vc.type = type;
        vc.within_range_of_range = planner_views.within_range_of_range;
        vc.contour_beyond_range = planner_views.contour_beyond_range;
        vc.ground_height = sc.scene.ground_plane.height;
        vc.min_height = sc.scene.ground_plane.enabled ? 0.5 : -1e9;
        vc.forCamera(sc.camera);  // the standoff tiling's range and footprint are the scene camera's
        views = generateCandidateViews(gt, vc);
      }
      std::vector<std::vector<int>> sets;
      for (const auto& v : views) {
        const Transform T = planner.cameraPose(v);
        DepthImage depth;
        LabelImage labels;
        sim.scene().rayCaster().render(cam, T, &depth, &labels, 0);
        const SegmentedFrame f = segmentDepth(cam, depth, &labels, T, SegmentationConfig{});
        sets.push_back(covered(gt, f.object_points, radius));
      }
      std::vector<char> done(gt.size(), 0), used(views.size(), 0);
      std::size_t total = 0;
      std::vector<double> curve;
      for (size_t step = 0; step < views.size(); ++step) {
        int best = -1;
        std::size_t best_gain = 0;
        for (size_t k = 0; k < views.size(); ++k) {
          if (used[k]) continue;
          std::size_t g = 0;
          for (int i : sets[k]) g += !done[i];
          if (best < 0 || g > best_gain) best = static_cast<int>(k), best_gain = g;
        }
        if (best < 0 || best_gain == 0) break;
        used[best] = 1;
        for (int i : sets[best]) total += !done[i], done[i] = 1;
        curve.push_back(static_cast<double>(total) / gt.size());
      }
      const double ceiling = curve.empty() ? 0.0 : curve.back();
      std::printf("%-24s %6zu %8.3f  ", type.c_str(), views.size(), ceiling);
      for (size_t k : {1, 2, 4, 6, 8, 12}) {
        if (k <= curve.size()) std::printf(" k=%zu: %.3f", k, curve[k - 1]);
      }
      std::printf("  (%zu views reach it)\n", curve.size());
      for (size_t k = 0; csv.is_open() && k < curve.size(); ++k)
        csv << sc.scene.target.mesh << "," << type << "," << views.size() << "," << ceiling << "," << k + 1 << ","
            << curve[k] << "\n";
      // A view space that sees nothing (a 150 m ship, a 25 m camera, the frontier's sphere) has a
      // ceiling too: 0, after 0 views.
      if (csv.is_open() && curve.empty()) csv << sc.scene.target.mesh << "," << type << "," << views.size() << ",0,0,0\n";
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mapnbv_view_space_ceiling: %s\n", e.what());
    return 1;
  }
  return 0;
}
