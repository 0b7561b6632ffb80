#pragma once
// Exact distance from points to a triangle mesh's surface (evaluation: how far predicted points
// lie from the object), with Embree's point queries over the mesh's BVH.
#include <memory>
#include <vector>

#include "mapnbv/common/types.h"
#include "mapnbv/sim/mesh.h"

namespace mapnbv {

class SurfaceDistance {
 public:
  explicit SurfaceDistance(const TriangleMesh& mesh);  // throws InputError on an empty mesh
  ~SurfaceDistance();
  SurfaceDistance(const SurfaceDistance&) = delete;
  SurfaceDistance& operator=(const SurfaceDistance&) = delete;

  // Squared distance of each point to the nearest point of the surface.
  std::vector<float> squaredDistances(const PointCloud& points) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Closest point to p on triangle (a, b, c) (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3f closestPointOnTriangle(const Eigen::Vector3f& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                                       const Eigen::Vector3f& c);

}  // namespace mapnbv
