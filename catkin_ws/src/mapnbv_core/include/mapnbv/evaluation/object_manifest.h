#pragma once
// Mesh manifests (written by generate_objects.py and fetch_flightgear.py): the objects that the
// completion data, its evaluation and the benchmarks are made of, and the split of a set of
// objects into training and validation objects (by object, never by view).
//
// A manifest is YAML with a top-level list, or `objects: [...]`, of {file (relative to the
// manifest's folder), class, up_axis (default z), drop_objects: [...], id}; an optional top-level
// `drop_objects: [...]` applies to every entry.
#include <cstdint>
#include <string>
#include <vector>

namespace mapnbv {

struct ManifestObject {
  std::string id;
  std::string cls;
  std::string file;      // resolved path
  std::string file_rel;  // as written in the manifest
  std::string up_axis = "z";
  std::vector<std::string> drop_objects;
  std::string manifest;  // the file it came from
  std::string source;    // the manifest's folder name (procedural, flightgear, ...)
  std::string split;     // train | val, after assignSplits
};

// Throws InputError naming the file and entry on a missing file, bad YAML, missing file/class,
// an unknown up axis, or an id/class unfit for CSV output. `default_up_axis`: for entries
// without one.
std::vector<ManifestObject> readManifest(const std::string& path, const std::string& default_up_axis = "z");

// A manifest, or every mesh file under a folder (obj, ply, stl, off, ac, dae, 3ds, fbx, gltf,
// glb; sorted; id = file stem, class = `cls` or else the file's folder name, source = the
// folder's name, up axis `up_axis`). Throws InputError naming `where` when the path is missing,
// or a folder holds no meshes.
std::vector<ManifestObject> readObjects(const std::string& path, const std::string& where, const std::string& up_axis = "z",
                                        const std::string& cls = "");

// Per class, objects are ranked by a hash of (seed, id); the lowest round(val_fraction * n) are
// val, at least one when the class has >= 3 objects (and val_fraction > 0), never all of them.
// Independent of manifest order and of other classes.
void assignSplits(std::vector<ManifestObject>* objects, double val_fraction, std::uint64_t seed);

}  // namespace mapnbv
