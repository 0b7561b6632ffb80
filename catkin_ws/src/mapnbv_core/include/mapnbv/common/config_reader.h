#pragma once
// Strict reader for YAML configuration: every key is typed and range-checked, unknown keys are
// errors (a typo must not silently fall back to a default). The ROS wrappers convert rosparam
// trees to YAML and use the same reader, so the batch tools and the nodes validate identically.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <set>
#include <string>
#include <vector>

#include "mapnbv/common/errors.h"

namespace mapnbv {

class ConfigReader {
 public:
  // `node` must be a map (or null/absent = empty). `where` names it in messages, e.g. "scene.yaml:camera".
  ConfigReader(const YAML::Node& node, std::string where);

  static ConfigReader fromFile(const std::string& path);
  // `path` with `overlay` (a profile's file, when non-empty) merged over it: maps key by key,
  // recursively; anything else the overlay gives replaces the base's. Errors name both files.
  static ConfigReader fromFile(const std::string& path, const std::string& overlay);

  bool has(const std::string& key) const;
  // Read `key` into `value` if present (value keeps its default otherwise). Throw InputError
  // naming `where.key` on a wrong type.
  void get(const std::string& key, double* value);
  void get(const std::string& key, int* value);
  void get(const std::string& key, bool* value);
  void get(const std::string& key, std::string* value);
  void get(const std::string& key, std::vector<double>* value);
  void get(const std::string& key, std::vector<std::string>* value);
  void get(const std::string& key, std::vector<std::vector<double>>* value);  // list of number lists
  void get(const std::string& key, Eigen::Vector3d* value);
  // Required variants throw when the key is absent.
  template <typename T>
  void require(const std::string& key, T* value) {
    if (!has(key)) fail(key, "required key is missing");
    get(key, value);
  }
  // Sub-map reader; marks the key as used. Absent key -> reader over an empty map.
  ConfigReader child(const std::string& key);
  // Sequence of sub-maps.
  std::vector<ConfigReader> children(const std::string& key);

  // Range checks, naming the key.
  void checkPositive(const std::string& key, double value) const;
  void checkNonNegative(const std::string& key, double value) const;
  void checkRange(const std::string& key, double value, double lo, double hi) const;
  void checkOneOf(const std::string& key, const std::string& value,
                  const std::vector<std::string>& allowed) const;

  // Throw if the map has keys that were never read (call after reading everything).
  void rejectUnknownKeys() const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::string& where() const { return where_; }
  // Directory of the file this reader came from ("" if none): relative paths resolve against it.
  const std::string& baseDir() const { return base_dir_; }
  // Resolve a path from this config relative to baseDir().
  std::string resolvePath(const std::string& path) const;

 private:
  YAML::Node node_;
  std::string where_;
  std::string base_dir_;
  std::set<std::string> used_;
};

}  // namespace mapnbv
