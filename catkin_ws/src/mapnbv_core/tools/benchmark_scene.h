#pragma once
// The scene the planning benchmarks share: a mesh scaled to 20 m standing 2 m above the ground,
// its full surface as the "prediction" (the best a completion network could do), and two
// captures from candidate views 0 and 1 (one side, as after a first round) fused into an
// observed cloud and an OctoMap.
#include <string>
#include <vector>

#include "mapnbv/common/transforms.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/mesh_io.h"
#include "mapnbv/sim/ray_caster.h"
#include "mapnbv/sim/surface_sampling.h"

namespace mapnbv {

struct BenchmarkScene {
  RayCaster ray_caster;
  PointCloud predicted;
  std::vector<CandidateView> views;  // cfg.candidates around the prediction
  PointCloud observed;               // voxel-downsampled at cfg.voxel_size
  SceneOccupancy occupancy{0.5, 60.0};
};

inline void makeBenchmarkScene(const std::string& mesh_path, int points, const NbvPlannerConfig& cfg, int threads,
                               BenchmarkScene* scene) {
  TriangleMesh mesh = loadMesh(mesh_path);
  MeshPlacement place;
  place.size = 20.0;
  place.position = Eigen::Vector3d(0, 0, 2);
  placeMesh(place, mesh_path, &mesh);
  scene->ray_caster.addMesh(mesh, Label::kTarget);
  scene->ray_caster.commit();
  scene->predicted = sampleSurface(mesh, points, 1);
  scene->views = generateCandidateViews(scene->predicted, cfg.candidates);
  const CameraModel cam = CameraModel::fromConfig(cfg.camera);
  PointCloud observed;
  for (int v : {0, 1}) {
    Transform T = scene->views[v].pose();
    T.linear() = T.linear() * opticalToBodyRotation();
    DepthImage depth;
    LabelImage labels;
    scene->ray_caster.render(cam, T, &depth, &labels, threads);
    const SegmentedFrame f = segmentDepth(cam, depth, &labels, T, SegmentationConfig{});
    observed.insert(observed.end(), f.object_points.begin(), f.object_points.end());
    scene->occupancy.insertScan(f.sensor_origin, f.scene_points, f.free_rays_end);
  }
  scene->observed = voxelDownsample(observed, cfg.voxel_size);
}

}  // namespace mapnbv
