#pragma once
// Triangle meshes and the placement of a loaded mesh in the world.
#include <string>
#include <vector>

#include "mapnbv/common/types.h"

namespace mapnbv {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3i> triangles;

  bool empty() const { return triangles.empty(); }
  Eigen::AlignedBox3f bounds() const;
  double surfaceArea() const;
  void transform(const Eigen::Affine3d& t);
  void append(const TriangleMesh& other);
};

// How a mesh file is turned into world geometry (paper objects are often Y-up).
struct MeshPlacement {
  std::string up_axis = "z";   // which file axis points up: x, y, z, -x, -y, -z
  double size = 0.0;           // > 0: scale so the longest bounding-box side is `size` metres
  double scale = 1.0;          // used when size == 0
  // Anisotropic scale along world x, y, z (after the up-axis rotation, before `size`): varies an
  // object's proportions (completion training data). Ones: as the file is.
  Eigen::Vector3d stretch = Eigen::Vector3d::Ones();
  // Before the pose is applied the mesh is moved so its bounding box is centred in x/y and
  // its lowest point is at z = 0 ("bottom_center"), or centred in all axes ("center"), or kept.
  std::string anchor = "bottom_center";
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw_deg = 0.0;
};

// Rotation taking the file's up axis to world +z.
Eigen::Matrix3d upAxisRotation(const std::string& up_axis);

// Apply a placement; throws InputError naming `name` on an unknown up axis or bad scale.
void placeMesh(const MeshPlacement& placement, const std::string& name, TriangleMesh* mesh);

}  // namespace mapnbv
