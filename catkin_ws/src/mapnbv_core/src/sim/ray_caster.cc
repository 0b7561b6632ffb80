#include "mapnbv/sim/ray_caster.h"

#include <embree3/rtcore.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "mapnbv/common/errors.h"

namespace mapnbv {

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
};

RayCaster::RayCaster() : impl_(new Impl) {
  impl_->device = rtcNewDevice("threads=1");  // we parallelise over rows ourselves
  if (!impl_->device) throw std::runtime_error("Embree: cannot create device");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
}

RayCaster::~RayCaster() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

void RayCaster::addMesh(const TriangleMesh& mesh, Label label) {
  if (committed_) throw std::logic_error("RayCaster::addMesh after commit");
  if (mesh.empty()) return;
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    v[3 * i + 0] = mesh.vertices[i].x();
    v[3 * i + 1] = mesh.vertices[i].y();
    v[3 * i + 2] = mesh.vertices[i].z();
  }
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(unsigned), mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  if (geometry_labels_.size() <= id) geometry_labels_.resize(id + 1, Label::kBackground);
  geometry_labels_[id] = label;
  num_triangles_ += mesh.triangles.size();
}

void RayCaster::commit() {
  rtcCommitScene(impl_->scene);
  committed_ = true;
}

void RayCaster::render(const CameraModel& camera, const Transform& T_world_camera, DepthImage* depth,
                       LabelImage* labels, int threads) const {
  if (!committed_) throw std::logic_error("RayCaster::render before commit");
  const int w = camera.width(), h = camera.height();
  depth->resize(w, h, std::numeric_limits<float>::infinity());
  if (labels) labels->resize(w, h, static_cast<std::uint8_t>(Label::kBackground));
  const Eigen::Matrix3f R = T_world_camera.linear().cast<float>();
  const Eigen::Vector3f o = T_world_camera.translation().cast<float>();
  const float zmin = static_cast<float>(camera.minRange());
  const float zmax = static_cast<float>(camera.maxRange());
  const int n_threads = threads > 0 ? threads : omp_get_max_threads();

  // Packets of 16 rays along a row: coherent, so Embree traverses them together.
#pragma omp parallel for schedule(dynamic, 4) num_threads(n_threads)
  for (int v = 0; v < h; ++v) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    float zscale[16];
    for (int u0 = 0; u0 < w; u0 += 16) {
      for (int k = 0; k < 16; ++k) {
        const int u = u0 + k;
        valid[k] = u < w ? -1 : 0;
        const Eigen::Vector3f ray_c = camera.pixelRay(std::min(u, w - 1), v);  // z = 1
        const float len = ray_c.norm();
        const Eigen::Vector3f d = R * (ray_c / len);
        zscale[k] = 1.0f / len;  // depth z = distance * (1 / |ray|)
        rh.ray.org_x[k] = o.x();
        rh.ray.org_y[k] = o.y();
        rh.ray.org_z[k] = o.z();
        rh.ray.dir_x[k] = d.x();
        rh.ray.dir_y[k] = d.y();
        rh.ray.dir_z[k] = d.z();
        rh.ray.tnear[k] = 0.f;
        rh.ray.tfar[k] = zmax * len;
        rh.ray.time[k] = 0.f;
        rh.ray.mask[k] = 0xFFFFFFFF;
        rh.ray.id[k] = k;
        rh.ray.flags[k] = 0;
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, impl_->scene, &ctx, &rh);
      for (int k = 0; k < 16 && u0 + k < w; ++k) {
        const unsigned g = rh.hit.geomID[k];
        if (g == RTC_INVALID_GEOMETRY_ID) continue;  // stays +inf: no return in range
        const float z = rh.ray.tfar[k] * zscale[k];
        if (z < zmin) {
          depth->at(u0 + k, v) = -std::numeric_limits<float>::infinity();
          continue;
        }
        depth->at(u0 + k, v) = z;
        if (labels) labels->at(u0 + k, v) = static_cast<std::uint8_t>(geometry_labels_[g]);
      }
    }
  }
}

void RayCaster::castRays(const std::vector<Eigen::Vector3f>& origins,
                         const std::vector<Eigen::Vector3f>& directions, float t_max,
                         std::vector<RayHit>* hits) const {
  if (!committed_) throw std::logic_error("RayCaster::castRays before commit");
  if (origins.size() != directions.size()) throw std::invalid_argument("castRays: size mismatch");
  hits->assign(origins.size(), RayHit{std::numeric_limits<float>::infinity(), Label::kBackground});
  const long n = static_cast<long>(origins.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = origins[i].x();
    rh.ray.org_y = origins[i].y();
    rh.ray.org_z = origins[i].z();
    rh.ray.dir_x = directions[i].x();
    rh.ray.dir_y = directions[i].y();
    rh.ray.dir_z = directions[i].z();
    rh.ray.tnear = 0.f;
    rh.ray.tfar = t_max;
    rh.ray.time = 0.f;
    rh.ray.mask = 0xFFFFFFFF;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &ctx, &rh);
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
      (*hits)[i].distance = rh.ray.tfar;
      (*hits)[i].label = geometry_labels_[rh.hit.geomID];
      // Geometric normal (unnormalised) of the hit face, for inside/outside tests.
      (*hits)[i].normal = Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    }
  }
}

}  // namespace mapnbv
