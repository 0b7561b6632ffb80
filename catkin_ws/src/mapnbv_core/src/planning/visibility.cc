#include "mapnbv/planning/visibility.h"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/registry.h"

namespace mapnbv {

VisibilityConfig VisibilityConfig::fromConfig(ConfigReader& r) {
  VisibilityConfig c;
  r.get("type", &c.type);
  r.get("hpr_radius_exponent", &c.hpr_radius_exponent);
  r.get("zbuffer_scale", &c.zbuffer_scale);
  r.get("zbuffer_tolerance", &c.zbuffer_tolerance);
  r.get("surfel_radius_scale", &c.surfel_radius_scale);
  r.get("surfel_neighbours", &c.surfel_neighbours);
  r.get("surfel_own_surface_distance", &c.surfel_own_surface_distance);
  r.get("surfel_own_surface_height", &c.surfel_own_surface_height);
  r.get("voxel_surfel_radius", &c.voxel_surfel_radius);
  r.checkOneOf("type", c.type, Registry<VisibilityEstimator>::types());
  r.checkRange("hpr_radius_exponent", c.hpr_radius_exponent, 0.5, 8.0);
  r.checkRange("zbuffer_scale", c.zbuffer_scale, 0.01, 4.0);
  r.checkNonNegative("zbuffer_tolerance", c.zbuffer_tolerance);
  r.checkRange("surfel_radius_scale", c.surfel_radius_scale, 0.1, 4.0);
  r.checkRange("surfel_neighbours", c.surfel_neighbours, 3, 32);
  r.checkRange("surfel_own_surface_distance", c.surfel_own_surface_distance, 0.0, 10.0);
  r.checkRange("surfel_own_surface_height", c.surfel_own_surface_height, 0.0, 2.0);
  r.checkRange("voxel_surfel_radius", c.voxel_surfel_radius, 0.3, 3.0);
  return c;
}

std::vector<int> pointsInView(const PointCloud& points, const CameraModel& camera, const Transform& T_world_camera) {
  const Transform T_cw = T_world_camera.inverse();
  const Eigen::Matrix3f R = T_cw.linear().cast<float>();
  const Eigen::Vector3f t = T_cw.translation().cast<float>();
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(points.size()); ++i)
    if (camera.inView(R * points[i] + t)) out.push_back(i);
  return out;
}

std::vector<int> hiddenPointRemoval(const PointCloud& points, const std::vector<int>& indices,
                                    const Eigen::Vector3d& viewpoint, double radius_exponent) {
  const int n = static_cast<int>(indices.size());
  if (n < 4) return indices;  // a hull needs 4 points; so few points hide nothing
  std::vector<Eigen::Vector3d> rel(n);
  double max_norm = 0.0;
  for (int k = 0; k < n; ++k) {
    rel[k] = points[indices[k]].cast<double>() - viewpoint;
    max_norm = std::max(max_norm, rel[k].norm());
  }
  if (!(max_norm > 0.0)) return indices;
  const double R = max_norm * std::pow(10.0, radius_exponent);
  // Flipped points plus the viewpoint (the origin), as coordinates for qhull.
  std::vector<coordT> coords(3 * (n + 1));
  for (int k = 0; k < n; ++k) {
    const double d = rel[k].norm();
    const Eigen::Vector3d f = d > 0.0 ? Eigen::Vector3d(rel[k] + 2.0 * (R - d) * rel[k] / d) : rel[k];
    coords[3 * k + 0] = f.x();
    coords[3 * k + 1] = f.y();
    coords[3 * k + 2] = f.z();
  }
  coords[3 * n + 0] = coords[3 * n + 1] = coords[3 * n + 2] = 0.0;

  qhT qh_qh;
  qhT* qh = &qh_qh;
  QHULL_LIB_CHECK
  qh_zero(qh, nullptr);
  char options[] = "qhull Qt Qs";
  FILE* devnull = std::fopen("/dev/null", "w");
  const int code = qh_new_qhull(qh, 3, n + 1, coords.data(), False, options, nullptr, devnull);
  std::vector<int> out;
  if (code == 0) {
    std::vector<char> on_hull(n + 1, 0);
    vertexT* vertex;
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      if (id >= 0 && id < n + 1) on_hull[id] = 1;
    }
    for (int k = 0; k < n; ++k)
      if (on_hull[k]) out.push_back(indices[k]);
  } else {
    out = indices;  // degenerate input (e.g. coplanar): nothing can be hidden reliably
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (devnull) std::fclose(devnull);
  return out;
}

namespace {

class HprVisibility : public VisibilityEstimator {
 public:
  explicit HprVisibility(const VisibilityConfig& c) : c_(c) {}
  std::vector<int> visible(const PointCloud& points, const CameraModel& camera,
                           const Transform& T_world_camera) const override {
    return hiddenPointRemoval(points, pointsInView(points, camera, T_world_camera), T_world_camera.translation(),
                              c_.hpr_radius_exponent);
  }

 private:
  VisibilityConfig c_;
};

class ZBufferVisibility : public VisibilityEstimator {
 public:
  explicit ZBufferVisibility(const VisibilityConfig& c) : c_(c) {}
  std::vector<int> visible(const PointCloud& points, const CameraModel& camera,
                           const Transform& T_world_camera) const override {
    const double s = c_.zbuffer_scale;
    const int w = std::max(1, static_cast<int>(camera.width() * s));
    const int h = std::max(1, static_cast<int>(camera.height() * s));
    const Transform T_cw = T_world_camera.inverse();
    const Eigen::Matrix3f R = T_cw.linear().cast<float>();
    const Eigen::Vector3f t = T_cw.translation().cast<float>();
    const std::vector<int> in_view = pointsInView(points, camera, T_world_camera);
    std::vector<float> zbuf(static_cast<size_t>(w) * h, std::numeric_limits<float>::infinity());
    std::vector<int> pixel(in_view.size());
    std::vector<float> depth(in_view.size());
    // Each point covers a disc of its spacing: splat it over the pixels it spans, so surfaces
    // sampled more sparsely than the buffer still occlude what is behind them.
    const double spacing = c_.point_spacing;
    for (size_t k = 0; k < in_view.size(); ++k) {
      const Eigen::Vector3f pc = R * points[in_view[k]] + t;
      double u, v;
      camera.project(pc, &u, &v);
      const int pu = std::min(w - 1, static_cast<int>(u * s)), pv = std::min(h - 1, static_cast<int>(v * s));
      pixel[k] = pv * w + pu;
      depth[k] = pc.z();
      const int rad = static_cast<int>(0.5 * spacing * camera.fx() * s / pc.z());  // floor: splat within the spacing
      for (int dv = -rad; dv <= rad; ++dv)
        for (int du = -rad; du <= rad; ++du) {
          const int uu = pu + du, vv = pv + dv;
          if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
          float& z = zbuf[static_cast<size_t>(vv) * w + uu];
          z = std::min(z, pc.z());
        }
    }
    const float tol = static_cast<float>(c_.zbuffer_tolerance > 0 ? c_.zbuffer_tolerance : 2.0 * spacing);
    std::vector<int> out;
    for (size_t k = 0; k < in_view.size(); ++k)
      if (depth[k] <= zbuf[pixel[k]] + tol) out.push_back(in_view[k]);
    return out;
  }

 private:
  VisibilityConfig c_;
};

MAPNBV_REGISTER(VisibilityEstimator, HprVisibility, "hpr");
MAPNBV_REGISTER(VisibilityEstimator, ZBufferVisibility, "zbuffer");

}  // namespace

std::vector<std::vector<int>> VisibilityEstimator::visibleTargets(const PointCloud& points,
                                                                  const std::vector<int>& targets,
                                                                  const CameraModel& camera,
                                                                  const std::vector<Transform>& T_world_cameras,
                                                                  int threads) const {
  std::vector<std::vector<int>> out(T_world_cameras.size());
  const int n = static_cast<int>(T_world_cameras.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : omp_get_max_threads())
  for (int k = 0; k < n; ++k) {
    const std::vector<int> vis = visible(points, camera, T_world_cameras[k]);  // sorted (both methods)
    std::set_intersection(vis.begin(), vis.end(), targets.begin(), targets.end(), std::back_inserter(out[k]));
  }
  return out;
}

std::unique_ptr<VisibilityEstimator> VisibilityEstimator::create(const VisibilityConfig& config) {
  return Registry<VisibilityEstimator>::create(config.type, config, "visibility.type");
}

}  // namespace mapnbv
