#include "mapnbv/common/config_reader.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace mapnbv {

namespace {
std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "undefined";
  }
}
}  // namespace

ConfigReader::ConfigReader(const YAML::Node& node, std::string where)
    : node_(node), where_(std::move(where)) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw InputError(where_, "expected a map of keys, got " + describe(node_));
  }
  // yaml-cpp keeps the first of repeated keys silently; a repeated key is almost always a mistake.
  if (node_ && node_.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!seen.insert(k).second) throw InputError(where_ + ":" + k, "key appears more than once");
    }
  }
}

ConfigReader ConfigReader::fromFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "config file does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path, std::string("not valid YAML: ") + e.what());
  }
  ConfigReader reader(root, path);
  // Resolve symlinks: relative paths are relative to where the file really is.
  reader.base_dir_ = std::filesystem::weakly_canonical(std::filesystem::absolute(path)).parent_path().string();
  return reader;
}

namespace {
YAML::Node loadYaml(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "config file does not exist");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path, std::string("not valid YAML: ") + e.what());
  }
}

YAML::Node merged(const YAML::Node& base, const YAML::Node& overlay) {
  if (!base || !base.IsMap() || !overlay || !overlay.IsMap()) return YAML::Clone(overlay && !overlay.IsNull() ? overlay : base);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : overlay) {
    const std::string key = kv.first.as<std::string>();
    out[key] = merged(base[key], kv.second);
  }
  return out;
}
}  // namespace

ConfigReader ConfigReader::fromFile(const std::string& path, const std::string& overlay) {
  if (overlay.empty()) return fromFile(path);
  const YAML::Node over = loadYaml(overlay);
  if (over && !over.IsNull() && !over.IsMap()) throw InputError(overlay, "expected a map (a profile's overrides)");
  ConfigReader reader(merged(loadYaml(path), over), path + " with " + overlay);
  reader.base_dir_ = std::filesystem::weakly_canonical(std::filesystem::absolute(path)).parent_path().string();
  return reader;
}

bool ConfigReader::has(const std::string& key) const {
  return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
}

void ConfigReader::fail(const std::string& key, const std::string& message) const {
  throw InputError(where_ + (key.empty() ? "" : ":" + key), message);
}

template <typename T>
static T scalarAs(const ConfigReader& r, const YAML::Node& n, const std::string& key,
                  const char* expected) {
  if (!n.IsScalar()) r.fail(key, std::string("expected ") + expected + ", got " + describe(n));
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    r.fail(key, std::string("expected ") + expected + ", got " + describe(n));
  }
}

void ConfigReader::get(const std::string& key, double* value) {
  used_.insert(key);
  if (!has(key)) return;
  const double v = scalarAs<double>(*this, node_[key], key, "a number");
  if (!std::isfinite(v)) fail(key, "expected a finite number");
  *value = v;
}

void ConfigReader::get(const std::string& key, int* value) {
  used_.insert(key);
  if (!has(key)) return;
  *value = scalarAs<int>(*this, node_[key], key, "an integer");
}

void ConfigReader::get(const std::string& key, bool* value) {
  used_.insert(key);
  if (!has(key)) return;
  *value = scalarAs<bool>(*this, node_[key], key, "true or false");
}

void ConfigReader::get(const std::string& key, std::string* value) {
  used_.insert(key);
  if (!has(key)) return;
  *value = scalarAs<std::string>(*this, node_[key], key, "a string");
}

void ConfigReader::get(const std::string& key, std::vector<double>* value) {
  used_.insert(key);
  if (!has(key)) return;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list of numbers, got " + describe(n));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double v = scalarAs<double>(*this, n[i], key + "[" + std::to_string(i) + "]", "a number");
    if (!std::isfinite(v)) fail(key + "[" + std::to_string(i) + "]", "expected a finite number");
    out.push_back(v);
  }
  *value = out;
}

void ConfigReader::get(const std::string& key, std::vector<std::string>* value) {
  used_.insert(key);
  if (!has(key)) return;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list of strings, got " + describe(n));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(scalarAs<std::string>(*this, n[i], key + "[" + std::to_string(i) + "]", "a string"));
  *value = out;
}

void ConfigReader::get(const std::string& key, std::vector<std::vector<double>>* value) {
  used_.insert(key);
  if (!has(key)) return;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list of lists of numbers, got " + describe(n));
  std::vector<std::vector<double>> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string item = key + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence()) fail(item, "expected a list of numbers, got " + describe(n[i]));
    std::vector<double> row;
    for (std::size_t j = 0; j < n[i].size(); ++j) {
      const double v = scalarAs<double>(*this, n[i][j], item + "[" + std::to_string(j) + "]", "a number");
      if (!std::isfinite(v)) fail(item, "expected finite numbers");
      row.push_back(v);
    }
    out.push_back(row);
  }
  *value = out;
}

void ConfigReader::get(const std::string& key, Eigen::Vector3d* value) {
  if (!has(key)) {
    used_.insert(key);
    return;
  }
  std::vector<double> v;
  get(key, &v);
  if (v.size() != 3) fail(key, "expected a list of 3 numbers [x, y, z], got " + std::to_string(v.size()));
  *value = Eigen::Vector3d(v[0], v[1], v[2]);
}

ConfigReader ConfigReader::child(const std::string& key) {
  used_.insert(key);
  ConfigReader c(has(key) ? node_[key] : YAML::Node(), where_ + ":" + key);
  c.base_dir_ = base_dir_;
  return c;
}

std::vector<ConfigReader> ConfigReader::children(const std::string& key) {
  used_.insert(key);
  std::vector<ConfigReader> out;
  if (!has(key)) return out;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list of maps, got " + describe(n));
  for (std::size_t i = 0; i < n.size(); ++i) {
    ConfigReader c(n[i], where_ + ":" + key + "[" + std::to_string(i) + "]");
    c.base_dir_ = base_dir_;
    out.push_back(std::move(c));
  }
  return out;
}

void ConfigReader::checkPositive(const std::string& key, double value) const {
  if (!(value > 0.0)) {
    std::ostringstream s;
    s << "expected a positive value, got " << value;
    fail(key, s.str());
  }
}

void ConfigReader::checkNonNegative(const std::string& key, double value) const {
  if (!(value >= 0.0)) {
    std::ostringstream s;
    s << "expected a value >= 0, got " << value;
    fail(key, s.str());
  }
}

void ConfigReader::checkRange(const std::string& key, double value, double lo, double hi) const {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << "expected a value in [" << lo << ", " << hi << "], got " << value;
    fail(key, s.str());
  }
}

void ConfigReader::checkOneOf(const std::string& key, const std::string& value,
                              const std::vector<std::string>& allowed) const {
  for (const auto& a : allowed)
    if (a == value) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "expected one of {" + list + "}, got '" + value + "'");
}

void ConfigReader::rejectUnknownKeys() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.as<std::string>();
    if (!used_.count(k)) {
      std::string known;
      for (const auto& u : used_) known += (known.empty() ? "" : ", ") + u;
      fail(k, "unknown key (known keys here: " + known + ")");
    }
  }
}

std::string ConfigReader::resolvePath(const std::string& path) const {
  if (path.empty()) return path;
  std::filesystem::path p(path);
  if (p.is_absolute() || base_dir_.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(base_dir_) / p).lexically_normal().string();
}

}  // namespace mapnbv
