// Benchmark (prints figures, asserts nothing): render time per frame on a large mesh, and
// segmentation + voxel fusion + OctoMap update per frame.
//   mapnbv_benchmark_sensing [--triangles N] [--frames F] [--threads T]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <string>
#include <vector>

#include "mapnbv/common/command_line.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/ray_caster.h"

using namespace mapnbv;
using Clock = std::chrono::steady_clock;

namespace {
const char* kUsage =
    "usage: mapnbv_benchmark_sensing [--triangles 100000] [--frames 50] [--threads 2]\n"
    "Render, segmentation, voxel fusion and OctoMap update per frame (prints figures).\n";
}  // namespace

// UV sphere with about `triangles` triangles, radius r.
static TriangleMesh sphere(int triangles, float r) {
  const int rings = std::max(4, static_cast<int>(std::sqrt(triangles / 2.0)));
  const int segs = std::max(4, triangles / (2 * rings));
  TriangleMesh m;
  for (int i = 0; i <= rings; ++i) {
    const double th = M_PI * i / rings;
    for (int j = 0; j < segs; ++j) {
      const double ph = 2 * M_PI * j / segs;
      m.vertices.emplace_back(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th));
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      const int a = i * segs + j, b = i * segs + (j + 1) % segs, c = a + segs, d = b + segs;
      m.triangles.emplace_back(a, c, b);
      m.triangles.emplace_back(b, c, d);
    }
  return m;
}

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv) {
  int triangles = 100000, frames = 50, threads = 2;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    if (p.flag() == "--triangles") triangles = p.intIn(8, 100000000);
    else if (p.flag() == "--frames") frames = p.intIn(1, 100000);
    else if (p.flag() == "--threads") threads = p.intIn(1, 256);
    else p.unknown();
  }
  RayCaster rc;
  const TriangleMesh mesh = sphere(triangles, 5.f);
  rc.addMesh(mesh, Label::kTarget);
  rc.commit();
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.1, 100.0);
  SegmentationConfig seg;
  VoxelCloud fused(0.1);
  SceneOccupancy octo(0.2, 30.0);
  std::vector<double> t_render, t_seg, t_fuse, t_octo;
  DepthImage depth;
  LabelImage labels;
  for (int f = 0; f < frames; ++f) {
    const double az = 2 * M_PI * f / frames;
    const Eigen::Vector3d p(9 * std::cos(az), 9 * std::sin(az), 1.0);
    const Transform T = poseFromXYZYaw(p, yawFacing(p, Eigen::Vector3d::Zero()));
    Transform Tc = T;
    Tc.linear() = T.linear() * opticalToBodyRotation();
    auto t0 = Clock::now();
    rc.render(cam, Tc, &depth, &labels, threads);
    auto t1 = Clock::now();
    SegmentedFrame fr = segmentDepth(cam, depth, &labels, Tc, seg);
    auto t2 = Clock::now();
    fused.insert(fr.object_points);
    auto t3 = Clock::now();
    octo.insertScan(fr.sensor_origin, fr.scene_points, fr.free_rays_end);
    auto t4 = Clock::now();
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    t_render.push_back(ms(t0, t1));
    t_seg.push_back(ms(t1, t2));
    t_fuse.push_back(ms(t2, t3));
    t_octo.push_back(ms(t3, t4));
  }
  std::printf("mesh: %zu triangles, image 640x480, %d frames, %d render threads\n", rc.numTriangles(), frames, threads);
  std::printf("render (depth+labels)     median %7.2f ms   (target <= 10 ms)\n", median(t_render));
  std::printf("segmentation              median %7.2f ms\n", median(t_seg));
  std::printf("voxel fusion              median %7.2f ms\n", median(t_fuse));
  std::printf("segmentation + fusion     median %7.2f ms   (target <= 20 ms)\n",
              median(t_seg) + median(t_fuse));
  std::printf("OctoMap ray insertion     median %7.2f ms   (stride %d: %zu rays/frame)\n", median(t_octo),
              seg.scene_stride, static_cast<size_t>(640 / seg.scene_stride) * (480 / seg.scene_stride));
  std::printf("fused voxels %zu, occupied octomap leaves %zu\n", fused.size(), octo.numOccupied());
  return 0;
}
