#include "mapnbv/sim/mesh_io.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "mapnbv/common/errors.h"

namespace mapnbv {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool nameMatches(const std::string& name, const std::vector<std::string>& patterns) {
  const std::string n = lower(name);
  for (const auto& raw : patterns) {
    const std::string p = lower(raw);
    if (!p.empty() && p.back() == '*') {
      if (n.compare(0, p.size() - 1, p, 0, p.size() - 1) == 0) return true;
    } else if (n == p) {
      return true;
    }
  }
  return false;
}

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
             const MeshLoadOptions& options, TriangleMesh* out) {
  if (nameMatches(node->mName.C_Str(), options.drop_objects)) return;
  const aiMatrix4x4 world = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
    if (nameMatches(m->mName.C_Str(), options.drop_objects)) continue;
    const int offset = static_cast<int>(out->vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D p = world * m->mVertices[v];
      out->vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out->triangles.emplace_back(offset + face.mIndices[0], offset + face.mIndices[1],
                                  offset + face.mIndices[2]);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], world, options, out);
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("mesh", "no mesh file given");
  if (!fs::exists(path)) throw InputError(path, "mesh file does not exist");
  if (fs::is_directory(path)) throw InputError(path, "expected a mesh file, got a directory");
  if (fs::file_size(path) == 0) throw InputError(path, "mesh file is empty");

  Assimp::Importer importer;
  std::string ext = lower(fs::path(path).extension().string());
  if (ext.empty() || !importer.IsExtensionSupported(ext)) {
    std::string supported;
    importer.GetExtensionList(supported);
    throw InputError(path, "unknown mesh format '" + ext + "' (Assimp reads: " + supported + ")");
  }
  // Validate the raw import before any post-processing: Assimp's post-processing steps crash
  // on corrupt data (e.g. a truncated binary PLY) instead of reporting it.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  if (scene && scene->mRootNode) {
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                         aiProcess_SortByPType);
  }
  if (!scene || !scene->mRootNode) {
    throw InputError(path, std::string("cannot read mesh (corrupt or not a ") + ext + " file): " +
                               importer.GetErrorString());
  }
  TriangleMesh mesh;
  collect(scene, scene->mRootNode, aiMatrix4x4(), options, &mesh);
  if (mesh.triangles.empty()) throw InputError(path, "mesh has no triangles");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) throw InputError(path, "mesh has non-finite (NaN/inf) vertex coordinates");
  // Drop degenerate triangles; they carry no surface and upset samplers.
  std::vector<Eigen::Vector3i> kept;
  kept.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f a = mesh.vertices[t[0]];
    if ((mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).squaredNorm() > 0.f) kept.push_back(t);
  }
  mesh.triangles.swap(kept);
  if (mesh.triangles.empty() || !(mesh.surfaceArea() > 0.0))
    throw InputError(path, "mesh has zero surface area (all triangles degenerate)");
  return mesh;
}

void writeObj(const std::string& path, const TriangleMesh& mesh) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "cannot open for writing");
  for (const auto& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

}  // namespace mapnbv
