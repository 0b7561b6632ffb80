#pragma once
// Registry of implementations chosen by a `type:` key in YAML (as mav_active_3d_planning does):
// a new strategy is a new class registered under a name, not a new branch in an if-chain.
//
//   MAPNBV_REGISTER(VisibilityEstimator, HprVisibility, "hpr");  // in the .cc of the class
//   auto v = Registry<VisibilityEstimator>::create("hpr", config);
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mapnbv/common/errors.h"

namespace mapnbv {

// Base must declare `using Config = ...;` (what factories receive).
template <typename Base>
class Registry {
 public:
  using Config = typename Base::Config;
  using Factory = std::function<std::unique_ptr<Base>(const Config&)>;

  static bool add(const std::string& type, Factory f) {
    factories()[type] = std::move(f);
    return true;
  }
  // Throws InputError naming `key` (e.g. "visibility.type") and the known types.
  static std::unique_ptr<Base> create(const std::string& type, const Config& config,
                                      const std::string& key = "type") {
    auto it = factories().find(type);
    if (it == factories().end()) {
      std::string known;
      for (const auto& t : types()) known += (known.empty() ? "" : ", ") + t;
      throw InputError(key, "unknown type '" + type + "' (known: " + known + ")");
    }
    return it->second(config);
  }
  static std::vector<std::string> types() {
    std::vector<std::string> out;
    for (const auto& kv : factories()) out.push_back(kv.first);
    return out;
  }

 private:
  static std::map<std::string, Factory>& factories() {
    static std::map<std::string, Factory> f;
    return f;
  }
};

}  // namespace mapnbv

#define MAPNBV_REGISTRY_CONCAT_(a, b) a##b
#define MAPNBV_REGISTRY_CONCAT(a, b) MAPNBV_REGISTRY_CONCAT_(a, b)
// Registers Derived (constructible from Base::Config) under `name`.
#define MAPNBV_REGISTER(Base, Derived, name)                                                          \
  static const bool MAPNBV_REGISTRY_CONCAT(mapnbv_registered_, __LINE__) = ::mapnbv::Registry<Base>::add( \
      name, [](const typename Base::Config& c) -> std::unique_ptr<Base> { return std::make_unique<Derived>(c); })
