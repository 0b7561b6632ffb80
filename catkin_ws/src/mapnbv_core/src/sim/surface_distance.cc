#include "mapnbv/sim/surface_distance.h"

#include <embree3/rtcore.h>

#include <limits>
#include <stdexcept>

#include "mapnbv/common/errors.h"

namespace mapnbv {

Eigen::Vector3f closestPointOnTriangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                       const Eigen::Vector3f& c) {
  const Eigen::Vector3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.f && d2 <= 0.f) return a;
  const Eigen::Vector3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.f && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.f && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = 1.f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct SurfaceDistance::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  TriangleMesh mesh;
};

namespace {

struct QueryState {
  const TriangleMesh* mesh;
  Eigen::Vector3f p;
  float best2 = std::numeric_limits<float>::infinity();
};

bool onPrimitive(RTCPointQueryFunctionArguments* args) {
  auto* q = static_cast<QueryState*>(args->userPtr);
  const Eigen::Vector3i& t = q->mesh->triangles[args->primID];
  const Eigen::Vector3f c =
      closestPointOnTriangle(q->p, q->mesh->vertices[t[0]], q->mesh->vertices[t[1]], q->mesh->vertices[t[2]]);
  const float d2 = (c - q->p).squaredNorm();
  if (d2 < q->best2) {
    q->best2 = d2;
    args->query->radius = std::sqrt(d2);  // shrink the search
    return true;
  }
  return false;
}

}  // namespace

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh) : impl_(new Impl) {
  if (mesh.empty()) throw InputError("surface mesh", "is empty: no surface to measure distances to");
  impl_->mesh = mesh;
  impl_->device = rtcNewDevice("threads=1");
  if (!impl_->device) throw std::runtime_error("Embree: cannot create device");
  impl_->scene = rtcNewScene(impl_->device);
  RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.vertices[i][k];
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                              3 * sizeof(unsigned), mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl_->scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl_->scene);
}

SurfaceDistance::~SurfaceDistance() {
  if (impl_->scene) rtcReleaseScene(impl_->scene);
  if (impl_->device) rtcReleaseDevice(impl_->device);
}

std::vector<float> SurfaceDistance::squaredDistances(const PointCloud& points) const {
  std::vector<float> out(points.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (long i = 0; i < static_cast<long>(points.size()); ++i) {
    QueryState s{&impl_->mesh, points[i]};
    RTCPointQuery q;
    q.x = points[i].x(), q.y = points[i].y(), q.z = points[i].z();
    q.radius = std::numeric_limits<float>::infinity();
    q.time = 0.f;
    RTCPointQueryContext ctx;
    rtcInitPointQueryContext(&ctx);
    rtcPointQuery(impl_->scene, &q, &ctx, onPrimitive, &s);
    out[i] = s.best2;
  }
  return out;
}

}  // namespace mapnbv
