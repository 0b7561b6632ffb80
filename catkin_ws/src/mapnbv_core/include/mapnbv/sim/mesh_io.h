#pragma once
// Mesh loading through Assimp (OBJ, PLY, STL, OFF, glTF, COLLADA, AC3D, ...) and writing.
#include <string>
#include <vector>

#include "mapnbv/sim/mesh.h"

namespace mapnbv {

struct MeshLoadOptions {
  // Node/object names to drop (helper geometry of real models: wakes, propeller discs...).
  // A trailing '*' matches any suffix; matching is case-insensitive.
  std::vector<std::string> drop_objects;
};

// Load all triangles of a mesh file, with node transforms applied. Throws InputError naming the
// file when it is missing, unreadable, of an unknown format, empty, has non-finite vertices,
// or has zero surface area.
TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options = {});

// Wavefront OBJ writer (for tests and exported scenes).
void writeObj(const std::string& path, const TriangleMesh& mesh);

}  // namespace mapnbv
