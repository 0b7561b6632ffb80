#include "mapnbv/sim/mesh.h"

#include <cmath>

#include "mapnbv/common/errors.h"

namespace mapnbv {

Eigen::AlignedBox3f TriangleMesh::bounds() const {
  Eigen::AlignedBox3f box;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) box.extend(vertices[t[k]]);
  return box;
}

double TriangleMesh::surfaceArea() const {
  double area = 0.0;
  for (const auto& t : triangles) {
    const Eigen::Vector3d a = vertices[t[0]].cast<double>();
    area += 0.5 * (vertices[t[1]].cast<double>() - a).cross(vertices[t[2]].cast<double>() - a).norm();
  }
  return area;
}

void TriangleMesh::transform(const Eigen::Affine3d& t) {
  for (auto& v : vertices) v = (t * v.cast<double>()).cast<float>();
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.push_back(t + Eigen::Vector3i::Constant(offset));
}

Eigen::Matrix3d upAxisRotation(const std::string& up_axis) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  if (up_axis == "z") return Eigen::Matrix3d::Identity();
  if (up_axis == "-z") return AngleAxisd(M_PI, Vector3d::UnitX()).toRotationMatrix();
  // Y-up (glTF, AC3D, most modelling tools): rotate +90 deg about x, so +y -> +z, +z -> -y.
  if (up_axis == "y") return AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
  if (up_axis == "-y") return AngleAxisd(-M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
  if (up_axis == "x") return AngleAxisd(-M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
  if (up_axis == "-x") return AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
  throw InputError("up_axis", "expected one of x, y, z, -x, -y, -z, got '" + up_axis + "'");
}

void placeMesh(const MeshPlacement& placement, const std::string& name, TriangleMesh* mesh) {
  Eigen::Affine3d up = Eigen::Affine3d::Identity();
  try {
    up.linear() = upAxisRotation(placement.up_axis);
  } catch (const InputError& e) {
    throw InputError(name + ":up_axis", e.what());
  }
  if (!(placement.stretch.minCoeff() > 0.0) || !placement.stretch.allFinite())
    throw InputError(name + ":stretch", "expected three positive finite factors");
  up.prescale(placement.stretch);  // stretch along the world axes, after the up-axis rotation
  mesh->transform(up);
  Eigen::AlignedBox3f box = mesh->bounds();
  const double longest = box.sizes().maxCoeff();
  double scale = placement.scale;
  if (placement.size > 0.0) {
    if (!(longest > 0.0)) throw InputError(name, "mesh has zero extent, cannot scale it to a size");
    scale = placement.size / longest;
  }
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw InputError(name + ":scale", "expected a positive finite scale");

  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  const Eigen::Vector3d c = box.center().cast<double>();
  if (placement.anchor == "bottom_center") {
    anchor = Eigen::Vector3d(c.x(), c.y(), box.min().z());
  } else if (placement.anchor == "center") {
    anchor = c;
  } else if (placement.anchor != "origin") {
    throw InputError(name + ":anchor", "expected bottom_center, center or origin, got '" + placement.anchor + "'");
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translate(placement.position);
  t.rotate(Eigen::AngleAxisd(placement.yaw_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
  t.scale(scale);
  t.translate(-anchor);
  mesh->transform(t);
}

}  // namespace mapnbv
