#pragma once
// Shared fixtures for the core gtests: analytic meshes and temporary files.
#include <cmath>
#include <filesystem>
#include <map>
#include <fstream>
#include <random>
#include <string>
#include <system_error>
#include <vector>

#include "mapnbv/common/types.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/sim/mesh.h"

namespace mapnbv {
namespace test {

// A planner with a small camera (160 x 120), straight-line distances and `voxel_size` voxels:
// quick decisions for the planner tests.
inline NbvPlannerConfig smallPlannerConfig(double voxel_size = 0.1) {
  NbvPlannerConfig c;
  c.camera.width = 160;
  c.camera.height = 120;
  c.voxel_size = voxel_size;
  c.visibility.point_spacing = voxel_size;
  c.distance = "euclidean";
  return c;
}

// n points evenly spread over a sphere of radius r about c (Fibonacci lattice).
inline PointCloud fibonacciSphere(int n, float r, const Eigen::Vector3f& c = Eigen::Vector3f::Zero()) {
  PointCloud pts;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, rr = std::sqrt(1.0 - z * z);
    pts.emplace_back(c + r * Eigen::Vector3f(rr * std::cos(golden * i), rr * std::sin(golden * i), z));
  }
  return pts;
}

// Axis-aligned box [lo, hi], outward (counter-clockwise) faces.
inline TriangleMesh box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

// A compact closed "3-D scan" of radius ~`radius` centred at the origin: an icosphere with
// smooth radial bumps (star-shaped, so it stays closed), outward faces.
inline TriangleMesh bumpyBlob(float radius, int subdivisions = 3) {
  TriangleMesh m;
  const float t = (1.f + std::sqrt(5.f)) / 2.f;
  const float v[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (const auto& p : v) m.vertices.push_back(Eigen::Vector3f(p[0], p[1], p[2]).normalized());
  for (const auto& tri : f) m.triangles.emplace_back(tri[0], tri[1], tri[2]);
  for (int s = 0; s < subdivisions; ++s) {
    std::vector<Eigen::Vector3i> next;
    std::map<std::pair<int, int>, int> mid;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return mid[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    for (const auto& tri : m.triangles) {
      const int a = middle(tri[0], tri[1]), b = middle(tri[1], tri[2]), c = middle(tri[2], tri[0]);
      next.insert(next.end(), {{tri[0], a, c}, {tri[1], b, a}, {tri[2], c, b}, {a, b, c}});
    }
    m.triangles = next;
  }
  for (auto& p : m.vertices) {
    const float bump = 0.15f * std::sin(3.f * p.x() + 1.f) * std::cos(2.f * p.y()) + 0.1f * std::sin(4.f * p.z());
    p *= radius * (1.f + bump);
  }
  return m;
}

// Folders made by tempDir, removed when the test program exits normally (a crash keeps them,
// for a look at what the test wrote).
struct TempDirs {
  std::vector<std::filesystem::path> made;
  ~TempDirs() {
    for (const auto& d : made) {
      std::error_code ec;
      std::filesystem::remove_all(d, ec);
    }
  }
};

inline std::string tempDir(const std::string& name) {
  static TempDirs dirs;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mapnbv_test_" + name + "_" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(dir);
  dirs.made.push_back(dir);
  return dir.string();
}

inline std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace test
}  // namespace mapnbv
