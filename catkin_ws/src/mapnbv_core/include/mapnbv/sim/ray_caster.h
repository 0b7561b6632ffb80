#pragma once
// Embree ray casting over labelled triangle meshes: depth and label images per camera, and
// generic ray queries (used for ground-truth exterior tests).
#include <memory>
#include <vector>

#include "mapnbv/common/types.h"
#include "mapnbv/sensing/camera_model.h"
#include "mapnbv/sensing/image.h"
#include "mapnbv/sim/mesh.h"

namespace mapnbv {

struct RayHit {
  float distance = 0.f;  // along the (unit) ray direction; +inf when nothing was hit
  Label label = Label::kBackground;
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // normal of the hit face, right-handed in its vertex order (outward for counter-clockwise faces)
};

class RayCaster {
 public:
  RayCaster();
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Add geometry; call commit() once after the last add.
  void addMesh(const TriangleMesh& mesh, Label label);
  void commit();
  std::size_t numTriangles() const { return num_triangles_; }

  // Render depth (z along the optical axis, metres; +inf no return within max range, -inf
  // closer than min range, as REP-118) and labels for a camera at T_world_camera (optical frame).
  // Rows are split across `threads` threads (0 = OpenMP default).
  void render(const CameraModel& camera, const Transform& T_world_camera, DepthImage* depth,
              LabelImage* labels, int threads = 0) const;

  // Closest hit along each ray (directions need not be normalised; distance is in units of
  // |direction|). Rays that hit nothing get +inf.
  void castRays(const std::vector<Eigen::Vector3f>& origins,
                const std::vector<Eigen::Vector3f>& directions, float t_max,
                std::vector<RayHit>* hits) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<Label> geometry_labels_;
  std::size_t num_triangles_ = 0;
  bool committed_ = false;
};

}  // namespace mapnbv
