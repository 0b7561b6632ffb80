// Visibility by ray casting against the points as surfels ("surfels" in visibility.h): each point
// is an Embree disc in the plane of its nearest neighbours, sized by their distance; a target is
// visible when the segment from the camera to it, short of its own disc, meets no disc.
#include <embree3/rtcore.h>
#include <omp.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "mapnbv/common/registry.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/planning/visibility.h"

namespace mapnbv {
namespace {

// One disc per point: radius (metres) and plane normal (unit; zero: a stray point, whose disc
// faces the ray).
struct Surfels {
  std::vector<float> radius;
  std::vector<Eigen::Vector3f> normal;
};

// Local planes from the k nearest neighbours found in a hash grid of cells of 1.5 x spacing
// (27 cells searched: neighbours up to ~1.5 x spacing are always found, some farther ones too).
Surfels makeSurfels(const PointCloud& points, const VisibilityConfig& c, int threads) {
  const int n = static_cast<int>(points.size());
  const float spacing = static_cast<float>(c.point_spacing);
  const float cell = 1.5f * spacing, isolated = 3.0f * spacing, max_radius = 2.0f * spacing;
  const VoxelCloud cells(cell);  // its voxel keys index the grid
  std::unordered_map<VoxelKey, std::vector<int>, VoxelKeyHash> grid;
  grid.reserve(n);
  for (int i = 0; i < n; ++i) grid[cells.keyOf(points[i])].push_back(i);
  Surfels s;
  s.radius.assign(n, spacing);
  s.normal.assign(n, Eigen::Vector3f::Zero());
  const int k = c.surfel_neighbours;
#pragma omp parallel num_threads(threads > 0 ? threads : omp_get_max_threads())
  {
  std::vector<std::pair<float, int>> near;
#pragma omp for schedule(static)
  for (int i = 0; i < n; ++i) {
    near.clear();
    const VoxelKey key = cells.keyOf(points[i]);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(VoxelKey(key.x() + dx, key.y() + dy, key.z() + dz));
          if (it == grid.end()) continue;
          for (int j : it->second)
            if (j != i) near.emplace_back((points[j] - points[i]).squaredNorm(), j);
        }
    if (static_cast<int>(near.size()) < k) continue;  // a stray point: a disc facing the ray
    // The radius from the k nearest, the plane from 3k (fewer points tilt it, as when six
    // random samples happen to lie along a line).
    const int m_plane = std::min(static_cast<int>(near.size()), 3 * k);
    std::partial_sort(near.begin(), near.begin() + m_plane, near.end());
    const float r_k = std::sqrt(near[k - 1].first);
    if (r_k > isolated) continue;
    Eigen::Vector3f mean = points[i];
    for (int m = 0; m < m_plane; ++m) mean += points[near[m].second];
    mean /= static_cast<float>(m_plane + 1);
    Eigen::Matrix3f cov = (points[i] - mean) * (points[i] - mean).transpose();
    for (int m = 0; m < m_plane; ++m) {
      const Eigen::Vector3f d = points[near[m].second] - mean;
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eig;
    eig.computeDirect(cov);
    s.normal[i] = eig.eigenvectors().col(0).normalized();  // smallest eigenvalue: the plane normal
    s.radius[i] = std::min(max_radius, static_cast<float>(c.surfel_radius_scale) * r_k);
  }
  }
  return s;
}

// The ray towards one target; Embree hands it to the filter below (the context comes first).
struct TargetContext {
  RTCIntersectContext embree;
  const PointCloud* points;
  const Surfels* surfels;
  const std::vector<int>* ids;  // primitive -> point, per geometry; the ray's id is its target
  float same_surface_distance, same_surface_height;
};

// A disc close to the target and in the target's tangent plane is the target's own surface, not
// something in front of it: rays towards points seen at a grazing angle pass such discs closely,
// and a small error in their planes would block them.
void ignoreOwnSurface(const RTCFilterFunctionNArguments* args) {
  const auto* c = reinterpret_cast<const TargetContext*>(args->context);
  for (unsigned k = 0; k < args->N; ++k) {
    if (args->valid[k] == 0) continue;
    const unsigned target = RTCRayN_id(args->ray, args->N, k);
    const Eigen::Vector3f& n = c->surfels->normal[target];
    if (n.squaredNorm() == 0.f) continue;  // a stray target has no plane to compare with
    const Eigen::Vector3f& p = (*c->points)[target];
    const unsigned geom = RTCHitN_geomID(args->hit, args->N, k), prim = RTCHitN_primID(args->hit, args->N, k);
    const Eigen::Vector3f d = (*c->points)[c->ids[geom][prim]] - p;
    if (d.squaredNorm() < c->same_surface_distance * c->same_surface_distance &&
        std::fabs(d.dot(n)) < c->same_surface_height)
      args->valid[k] = 0;
  }
}

class SurfelVisibility : public VisibilityEstimator {
 public:
  explicit SurfelVisibility(const VisibilityConfig& c) : c_(c) {
    device_ = rtcNewDevice("threads=1");  // we parallelise over views ourselves
    if (!device_) throw std::runtime_error("visibility.type surfels: Embree cannot create a device");
  }
  ~SurfelVisibility() override { rtcReleaseDevice(device_); }

  std::vector<int> visible(const PointCloud& points, const CameraModel& camera,
                           const Transform& T_world_camera) const override {
    std::vector<int> all(points.size());
    for (int i = 0; i < static_cast<int>(all.size()); ++i) all[i] = i;
    return visibleTargets(points, all, camera, {T_world_camera}, 1).front();
  }

  std::vector<std::vector<int>> visibleTargets(const PointCloud& points, const std::vector<int>& targets,
                                               const CameraModel& camera, const std::vector<Transform>& poses,
                                               int threads) const override {
    std::vector<std::vector<int>> out(poses.size());
    if (points.empty() || targets.empty()) return out;
    const Surfels surfels = makeSurfels(points, c_, threads);
    std::vector<int> ids[2];
    RTCScene scene = buildScene(points, surfels, ids);
    const int n = static_cast<int>(poses.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : omp_get_max_threads())
    for (int v = 0; v < n; ++v) out[v] = visibleFrom(scene, ids, points, surfels, targets, camera, poses[v]);
    rtcReleaseScene(scene);
    return out;
  }

 private:
  // One view: a ray per target in the field of view, traced as one coherent stream (sorted by
  // image tile, so neighbouring rays travel together through the tree).
  std::vector<int> visibleFrom(RTCScene scene, const std::vector<int> ids[2], const PointCloud& points,
                               const Surfels& surfels, const std::vector<int>& targets, const CameraModel& camera,
                               const Transform& T_world_camera) const {
    const Transform T_cw = T_world_camera.inverse();
    const Eigen::Matrix3f R = T_cw.linear().cast<float>();
    const Eigen::Vector3f t = T_cw.translation().cast<float>();
    const Eigen::Vector3f origin = T_world_camera.translation().cast<float>();
    constexpr int kTile = 16;  // pixels
    const int tiles_x = (camera.width() + kTile - 1) / kTile, tiles_y = (camera.height() + kTile - 1) / kTile;
    std::vector<int> in_view, tile_of, start(tiles_x * tiles_y + 1, 0);
    std::vector<int> out;
    for (int i : targets) {
      const Eigen::Vector3f pc = R * points[i] + t;
      if (!camera.inView(pc)) continue;
      const float dist = (points[i] - origin).norm();
      if (dist <= surfels.radius[i]) {  // the camera is within the target's disc: nothing can be in between
        out.push_back(i);
        continue;
      }
      double u, vv;
      camera.project(pc, &u, &vv);
      const int tile = std::min(tiles_y - 1, std::max(0, static_cast<int>(vv) / kTile)) * tiles_x +
                       std::min(tiles_x - 1, std::max(0, static_cast<int>(u) / kTile));
      in_view.push_back(i);
      tile_of.push_back(tile);
      ++start[tile + 1];
    }
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    std::vector<RTCRay> rays(in_view.size());
    for (std::size_t m = 0; m < in_view.size(); ++m) {
      const int i = in_view[m];
      const Eigen::Vector3f dir = points[i] - origin;
      RTCRay& ray = rays[start[tile_of[m]]++];
      ray.org_x = origin.x();
      ray.org_y = origin.y();
      ray.org_z = origin.z();
      ray.dir_x = dir.x();
      ray.dir_y = dir.y();
      ray.dir_z = dir.z();
      ray.tnear = 0.f;
      // Stop short of the target's own disc (and of its neighbours' where the surface bends).
      ray.tfar = 1.f - surfels.radius[i] / dir.norm();
      ray.time = 0.f;
      ray.mask = 0xFFFFFFFFu;
      ray.id = static_cast<unsigned>(i);  // the filter's target
      ray.flags = 0;
    }
    TargetContext context;
    rtcInitIntersectContext(&context.embree);
    context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    const bool own_surface = c_.surfel_own_surface_distance > 0.0 && c_.surfel_own_surface_height > 0.0;
    context.embree.filter = own_surface ? ignoreOwnSurface : nullptr;
    context.points = &points;
    context.surfels = &surfels;
    context.ids = ids;
    context.same_surface_distance = static_cast<float>(c_.surfel_own_surface_distance * c_.point_spacing);
    context.same_surface_height = static_cast<float>(c_.surfel_own_surface_height * c_.point_spacing);
    if (!rays.empty()) rtcOccluded1M(scene, &context.embree, rays.data(), rays.size(), sizeof(RTCRay));
    for (const RTCRay& ray : rays)
      if (ray.tfar >= 0.f) out.push_back(static_cast<int>(ray.id));  // Embree sets tfar to -inf when occluded
    std::sort(out.begin(), out.end());
    return out;
  }

  // Two geometries: discs in their local plane, and discs facing the ray for stray points.
  // ids[geometry][primitive] is the point of each disc.
  RTCScene buildScene(const PointCloud& points, const Surfels& s, std::vector<int> ids_out[2]) const {
    RTCScene scene = rtcNewScene(device_);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    for (int i = 0; i < static_cast<int>(points.size()); ++i)
      ids_out[s.normal[i].squaredNorm() > 0.f ? 0 : 1].push_back(i);
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<int>& ids = ids_out[pass];
      if (ids.empty()) continue;
      RTCGeometry g = rtcNewGeometry(device_, pass == 0 ? RTC_GEOMETRY_TYPE_ORIENTED_DISC_POINT
                                                        : RTC_GEOMETRY_TYPE_DISC_POINT);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), ids.size()));
      float* nrm = pass == 0 ? static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_NORMAL, 0,
                                                                           RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                                           ids.size()))
                             : nullptr;
      for (std::size_t m = 0; m < ids.size(); ++m) {
        const int i = ids[m];
        v[4 * m + 0] = points[i].x();
        v[4 * m + 1] = points[i].y();
        v[4 * m + 2] = points[i].z();
        v[4 * m + 3] = s.radius[i];
        if (nrm)
          for (int d = 0; d < 3; ++d) nrm[3 * m + d] = s.normal[i][d];
      }
      rtcCommitGeometry(g);
      rtcAttachGeometryByID(scene, g, pass);  // geometry ID = index into ids_out
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene);
    return scene;
  }

  VisibilityConfig c_;
  RTCDevice device_ = nullptr;
};

MAPNBV_REGISTER(VisibilityEstimator, SurfelVisibility, "surfels");

}  // namespace
}  // namespace mapnbv
