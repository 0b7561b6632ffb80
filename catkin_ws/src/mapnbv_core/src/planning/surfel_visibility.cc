// Visibility by ray casting against discs (Embree), two ways (visibility.h):
//  - "surfels": each point is a disc in the plane of its nearest neighbours, sized by their
//    distance; a target is visible when the segment from the camera to it, short of its own
//    disc, meets no disc.
//  - "voxel_surfels": each occupied voxel is one disc through its points' centroid, in the plane
//    of the points of it and its neighbours; one ray per voxel that holds targets answers for
//    all of them (the information gain counts voxels). About 3x fewer discs and rays.
#include <embree3/rtcore.h>
#include <omp.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <unordered_map>

#include "mapnbv/common/registry.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/planning/visibility.h"

namespace mapnbv {
namespace {

// Discs: centre, radius (metres) and plane normal (unit; zero: a stray, whose disc faces the ray).
struct Discs {
  PointCloud centre;
  std::vector<float> radius;
  std::vector<Eigen::Vector3f> normal;
};

// Local planes from the k nearest neighbours found in a hash grid of cells of 1.5 x spacing
// (27 cells searched: neighbours up to ~1.5 x spacing are always found, some farther ones too).
Discs pointSurfels(const PointCloud& points, const VisibilityConfig& c, int threads) {
  const int n = static_cast<int>(points.size());
  const float spacing = static_cast<float>(c.point_spacing);
  const float cell = 1.5f * spacing, isolated = 3.0f * spacing, max_radius = 2.0f * spacing;
  const VoxelCloud cells(cell);  // its voxel keys index the grid
  std::unordered_map<VoxelKey, std::vector<int>, VoxelKeyHash> grid;
  grid.reserve(n);
  for (int i = 0; i < n; ++i) grid[cells.keyOf(points[i])].push_back(i);
  Discs s;
  s.centre = points;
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

// Voxel surfels: one disc per occupied voxel (cells of point_spacing, the planner's voxels)
// through the centroid of its points, in the plane of the points of it and its 18 face and edge
// neighbours (the 8 corner cells, farthest away, tilt the plane at edges and thin parts: 1-1.5
// points of precision on the development objects), radius voxel_surfel_radius x point_spacing;
// fewer than 4 points there: a stray, facing the ray.
// disc_of[i] is point i's disc.
Discs voxelSurfels(const PointCloud& points, const VisibilityConfig& c, std::vector<int>* disc_of) {
  const VoxelCloud cells(c.point_spacing);
  std::unordered_map<VoxelKey, int, VoxelKeyHash> index;
  index.reserve(points.size());
  std::vector<VoxelKey> keys;
  std::vector<int> count;
  std::vector<Eigen::Vector3d> sum;
  std::vector<Eigen::Matrix3d> outer;
  disc_of->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const VoxelKey k = cells.keyOf(points[i]);
    const auto it = index.emplace(k, static_cast<int>(keys.size()));
    if (it.second) {
      keys.push_back(k);
      count.push_back(0);
      sum.emplace_back(Eigen::Vector3d::Zero());
      outer.emplace_back(Eigen::Matrix3d::Zero());
    }
    const int d = it.first->second;
    const Eigen::Vector3d q = points[i].cast<double>();
    ++count[d];
    sum[d] += q;
    outer[d] += q * q.transpose();
    (*disc_of)[i] = d;
  }
  const int n = static_cast<int>(keys.size());
  Discs s;
  s.centre.resize(n);
  s.radius.assign(n, static_cast<float>(c.voxel_surfel_radius * c.point_spacing));
  s.normal.assign(n, Eigen::Vector3f::Zero());
  for (int d = 0; d < n; ++d) {
    s.centre[d] = (sum[d] / count[d]).cast<float>();
    int m = 0;
    Eigen::Vector3d S = Eigen::Vector3d::Zero();
    Eigen::Matrix3d O = Eigen::Matrix3d::Zero();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (std::abs(dx) + std::abs(dy) + std::abs(dz) == 3) continue;  // not the corners
          const auto it = index.find(VoxelKey(keys[d].x() + dx, keys[d].y() + dy, keys[d].z() + dz));
          if (it == index.end()) continue;
          m += count[it->second];
          S += sum[it->second];
          O += outer[it->second];
        }
    if (m < 4) continue;  // a stray: a disc facing the ray
    const Eigen::Vector3d mean = S / m;
    const Eigen::Matrix3d cov = O / m - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    s.normal[d] = eig.eigenvectors().col(0).normalized().cast<float>();  // smallest eigenvalue
  }
  return s;
}

// The ray towards one target disc; Embree hands it to the filter below (the context comes first).
struct TargetContext {
  RTCIntersectContext embree;
  const Discs* discs;
  const std::vector<int>* ids;  // primitive -> disc, per geometry; the ray's id is its target disc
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
    const Eigen::Vector3f& n = c->discs->normal[target];
    if (n.squaredNorm() == 0.f) continue;  // a stray target has no plane to compare with
    const Eigen::Vector3f& p = c->discs->centre[target];
    const unsigned geom = RTCHitN_geomID(args->hit, args->N, k), prim = RTCHitN_primID(args->hit, args->N, k);
    const Eigen::Vector3f d = c->discs->centre[c->ids[geom][prim]] - p;
    if (d.squaredNorm() < c->same_surface_distance * c->same_surface_distance &&
        std::fabs(d.dot(n)) < c->same_surface_height)
      args->valid[k] = 0;
  }
}

// Discs in an Embree scene, and which of them a camera sees unobstructed.
class DiscScene {
 public:
  DiscScene(RTCDevice device, Discs discs, const VisibilityConfig& c) : discs_(std::move(discs)), c_(c) {
    scene_ = rtcNewScene(device);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    // Two geometries: discs in their plane, and discs facing the ray for strays.
    for (int i = 0; i < static_cast<int>(discs_.centre.size()); ++i)
      ids_[discs_.normal[i].squaredNorm() > 0.f ? 0 : 1].push_back(i);
    for (int pass = 0; pass < 2; ++pass) {
      const std::vector<int>& ids = ids_[pass];
      if (ids.empty()) continue;
      RTCGeometry g = rtcNewGeometry(device, pass == 0 ? RTC_GEOMETRY_TYPE_ORIENTED_DISC_POINT
                                                       : RTC_GEOMETRY_TYPE_DISC_POINT);
      auto* v = static_cast<float*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), ids.size()));
      float* nrm = pass == 0 ? static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_NORMAL, 0,
                                                                           RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                                           ids.size()))
                             : nullptr;
      for (std::size_t m = 0; m < ids.size(); ++m) {
        const int i = ids[m];
        for (int d = 0; d < 3; ++d) v[4 * m + d] = discs_.centre[i][d];
        v[4 * m + 3] = discs_.radius[i];
        if (nrm)
          for (int d = 0; d < 3; ++d) nrm[3 * m + d] = discs_.normal[i][d];
      }
      rtcCommitGeometry(g);
      rtcAttachGeometryByID(scene_, g, pass);  // geometry ID = index into ids_
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(scene_);
  }
  ~DiscScene() { rtcReleaseScene(scene_); }
  DiscScene(const DiscScene&) = delete;
  DiscScene& operator=(const DiscScene&) = delete;

  // The discs among `targets` (disc indices) a camera at T_world_camera sees, sorted: a ray per
  // target centre in the field of view, stopped one radius short, traced as one coherent stream
  // (sorted by image tile, so neighbouring rays travel together through the tree).
  std::vector<int> visible(const std::vector<int>& targets, const CameraModel& camera,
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
      const Eigen::Vector3f pc = R * discs_.centre[i] + t;
      if (!camera.inView(pc)) continue;
      const float dist = (discs_.centre[i] - origin).norm();
      if (dist <= discs_.radius[i]) {  // the camera is within the target's disc: nothing can be in between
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
      const Eigen::Vector3f dir = discs_.centre[i] - origin;
      RTCRay& ray = rays[start[tile_of[m]]++];
      ray.org_x = origin.x();
      ray.org_y = origin.y();
      ray.org_z = origin.z();
      ray.dir_x = dir.x();
      ray.dir_y = dir.y();
      ray.dir_z = dir.z();
      ray.tnear = 0.f;
      // Stop short of the target's own disc (and of its neighbours' where the surface bends).
      ray.tfar = 1.f - discs_.radius[i] / dir.norm();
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
    context.discs = &discs_;
    context.ids = ids_;
    context.same_surface_distance = static_cast<float>(c_.surfel_own_surface_distance * c_.point_spacing);
    context.same_surface_height = static_cast<float>(c_.surfel_own_surface_height * c_.point_spacing);
    if (!rays.empty()) rtcOccluded1M(scene_, &context.embree, rays.data(), rays.size(), sizeof(RTCRay));
    for (const RTCRay& ray : rays)
      if (ray.tfar >= 0.f) out.push_back(static_cast<int>(ray.id));  // Embree sets tfar to -inf when occluded
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  Discs discs_;
  VisibilityConfig c_;
  std::vector<int> ids_[2];  // primitive -> disc, per geometry
  RTCScene scene_ = nullptr;
};

// Both methods: discs from the points, then one ray per disc that holds a target.
class DiscVisibility : public VisibilityEstimator {
 public:
  explicit DiscVisibility(const VisibilityConfig& c) : c_(c) {
    device_ = rtcNewDevice("threads=1");  // we parallelise over views ourselves
    if (!device_) throw std::runtime_error("visibility.type " + c.type + ": Embree cannot create a device");
  }
  ~DiscVisibility() override { rtcReleaseDevice(device_); }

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
    std::vector<int> disc_of;  // empty: disc i is point i
    const DiscScene scene(device_, makeDiscs(points, threads, &disc_of), c_);
    std::vector<int> voxel_discs;  // the discs of the targets' voxels (point discs: the targets)
    if (!disc_of.empty()) {
      for (int i : targets) voxel_discs.push_back(disc_of[i]);
      std::sort(voxel_discs.begin(), voxel_discs.end());
      voxel_discs.erase(std::unique(voxel_discs.begin(), voxel_discs.end()), voxel_discs.end());
    }
    const std::vector<int>& target_discs = disc_of.empty() ? targets : voxel_discs;
    const int n = static_cast<int>(poses.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : omp_get_max_threads())
    for (int v = 0; v < n; ++v) {
      const std::vector<int> seen = scene.visible(target_discs, camera, poses[v]);
      if (disc_of.empty()) {
        out[v] = seen;
        continue;
      }
      // A voxel's answer holds for its targets in the field of view (sorted, as targets are).
      const Transform T_cw = poses[v].inverse();
      const Eigen::Matrix3f R = T_cw.linear().cast<float>();
      const Eigen::Vector3f t = T_cw.translation().cast<float>();
      for (int i : targets)
        if (std::binary_search(seen.begin(), seen.end(), disc_of[i]) && camera.inView(R * points[i] + t))
          out[v].push_back(i);
    }
    return out;
  }

 protected:
  // The discs for `points`; fills disc_of (point -> disc) unless disc i is point i.
  virtual Discs makeDiscs(const PointCloud& points, int threads, std::vector<int>* disc_of) const = 0;
  VisibilityConfig c_;

 private:
  RTCDevice device_ = nullptr;
};

class SurfelVisibility : public DiscVisibility {
 public:
  using DiscVisibility::DiscVisibility;

 protected:
  Discs makeDiscs(const PointCloud& points, int threads, std::vector<int>*) const override {
    return pointSurfels(points, c_, threads);
  }
};

class VoxelSurfelVisibility : public DiscVisibility {
 public:
  using DiscVisibility::DiscVisibility;

 protected:
  Discs makeDiscs(const PointCloud& points, int, std::vector<int>* disc_of) const override {
    return voxelSurfels(points, c_, disc_of);
  }
};

MAPNBV_REGISTER(VisibilityEstimator, SurfelVisibility, "surfels");
MAPNBV_REGISTER(VisibilityEstimator, VoxelSurfelVisibility, "voxel_surfels");

}  // namespace
}  // namespace mapnbv
