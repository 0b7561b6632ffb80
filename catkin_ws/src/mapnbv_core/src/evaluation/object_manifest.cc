#include "mapnbv/evaluation/object_manifest.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/random.h"

namespace mapnbv {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> stringList(const YAML::Node& n, const std::string& where) {
  if (!n || n.IsNull()) return {};
  if (!n.IsSequence()) throw InputError(where, "expected a list of strings");
  std::vector<std::string> out;
  for (const auto& x : n) {
    if (!x.IsScalar()) throw InputError(where, "expected a list of strings");
    out.push_back(x.as<std::string>());
  }
  return out;
}

std::string scalar(const YAML::Node& n, const std::string& where) {
  if (!n.IsScalar()) throw InputError(where, "expected a string");
  return n.as<std::string>();
}

}  // namespace

std::vector<ManifestObject> readManifest(const std::string& path, const std::string& default_up_axis) {
  if (!fs::exists(path)) throw InputError(path, "manifest does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path, std::string("not valid YAML: ") + e.what());
  }
  const fs::path base = fs::absolute(path).parent_path();
  YAML::Node list;
  std::vector<std::string> common_drop;
  if (root.IsSequence()) {
    list = root;
  } else if (root.IsMap()) {
    if (!root["objects"]) throw InputError(path, "expected a top-level list or an 'objects:' list");
    list = root["objects"];
    common_drop = stringList(root["drop_objects"], path + ":drop_objects");
  } else {
    throw InputError(path, "expected a top-level list or an 'objects:' list");
  }
  if (!list.IsSequence()) throw InputError(path + ":objects", "expected a list of objects");
  std::vector<ManifestObject> out;
  static const std::set<std::string> kAxes = {"x", "y", "z", "-x", "-y", "-z"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string where = path + ":objects[" + std::to_string(i) + "]";
    if (!e.IsMap()) throw InputError(where, "expected a map with file and class");
    if (!e["file"]) throw InputError(where + ":file", "required key is missing");
    if (!e["class"]) throw InputError(where + ":class", "required key is missing");
    ManifestObject o;
    o.file_rel = scalar(e["file"], where + ":file");
    o.file = fs::path(o.file_rel).is_absolute() ? o.file_rel : (base / o.file_rel).lexically_normal().string();
    o.cls = scalar(e["class"], where + ":class");
    o.up_axis = default_up_axis;
    if (e["up_axis"]) o.up_axis = scalar(e["up_axis"], where + ":up_axis");
    if (!kAxes.count(o.up_axis)) throw InputError(where + ":up_axis", "expected one of x, y, z, -x, -y, -z, got '" + o.up_axis + "'");
    o.drop_objects = common_drop;
    for (auto& d : stringList(e["drop_objects"], where + ":drop_objects")) o.drop_objects.push_back(d);
    o.id = e["id"] ? scalar(e["id"], where + ":id") : fs::path(o.file_rel).stem().string();
    if (o.id.empty() || o.cls.empty()) throw InputError(where, "id and class must not be empty");
    if (o.id.find_first_of(",\"\n") != std::string::npos || o.cls.find_first_of(",\"\n") != std::string::npos)
      throw InputError(where, "id and class must not contain commas, quotes or newlines (CSV output)");
    o.manifest = path;
    o.source = base.filename().string();
    out.push_back(o);
  }
  return out;
}

namespace {
bool isMeshFile(const fs::path& p) {
  static const std::set<std::string> ext = {".obj", ".ply", ".stl", ".off", ".ac", ".dae", ".3ds", ".fbx", ".gltf", ".glb"};
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), ::tolower);
  return ext.count(e) > 0;
}
}  // namespace

std::vector<ManifestObject> readObjects(const std::string& path, const std::string& where, const std::string& up_axis,
                                        const std::string& cls) {
  if (!fs::exists(path))
    throw InputError(where, "'" + path + "' does not exist (generate the data first: see models_onnx/DATA.md)");
  if (!fs::is_directory(path)) return readManifest(path, up_axis);
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(path))
    if (e.is_regular_file() && isMeshFile(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(where, "folder '" + path + "' holds no mesh files (obj, ply, stl, off, ac, dae, ...)");
  std::vector<ManifestObject> out;
  for (const auto& f : files) {
    ManifestObject o;
    o.id = f.stem().string();
    o.cls = cls.empty() ? f.parent_path().filename().string() : cls;
    o.source = fs::path(path).filename().string();
    o.file = fs::absolute(f).string();
    o.file_rel = fs::relative(f, path).string();
    o.up_axis = up_axis;
    o.manifest = path;
    out.push_back(o);
  }
  return out;
}

void assignSplits(std::vector<ManifestObject>* objects, double val_fraction, std::uint64_t seed) {
  std::map<std::string, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < objects->size(); ++i) by_class[(*objects)[i].cls].push_back(i);
  for (auto& kv : by_class) {
    auto& idx = kv.second;
    std::vector<std::pair<std::uint64_t, std::size_t>> ranked;
    for (auto i : idx) ranked.push_back({mix(seed, fnv1a((*objects)[i].id)), i});
    std::sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : (*objects)[a.second].id < (*objects)[b.second].id;
    });
    const int n = static_cast<int>(idx.size());
    int n_val = static_cast<int>(std::lround(val_fraction * n));
    if (val_fraction > 0.0 && n >= 3) n_val = std::max(n_val, 1);
    if (n >= 2) n_val = std::min(n_val, n - 1);
    else n_val = 0;
    for (int k = 0; k < n; ++k) (*objects)[ranked[k].second].split = k < n_val ? "val" : "train";
  }
}

}  // namespace mapnbv
