#include "mapnbv/sim/surface_sampling.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace mapnbv {

PointCloud sampleSurface(const TriangleMesh& mesh, int count, std::uint64_t seed) {
  PointCloud out;
  if (mesh.empty() || count <= 0) return out;
  std::vector<double> cumulative(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    total += 0.5 * (mesh.vertices[t[1]].cast<double>() - a).cross(mesh.vertices[t[2]].cast<double>() - a).norm();
    cumulative[i] = total;
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  out.reserve(count);
  for (int n = 0; n < count; ++n) {
    const double r = uni(rng) * total;
    const std::size_t i = std::min<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), r) - cumulative.begin(), cumulative.size() - 1);
    const auto& t = mesh.triangles[i];
    // Uniform point in a triangle (square-root parameterisation).
    const double s = std::sqrt(uni(rng)), b = uni(rng);
    const Eigen::Vector3d p = (1 - s) * mesh.vertices[t[0]].cast<double>() +
                              s * (1 - b) * mesh.vertices[t[1]].cast<double>() +
                              s * b * mesh.vertices[t[2]].cast<double>();
    out.push_back(p.cast<float>());
  }
  return out;
}

namespace {
std::vector<Eigen::Vector3f> fibonacciSphere(int n) {
  std::vector<Eigen::Vector3f> dirs;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    dirs.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  return dirs;
}
}  // namespace

PointCloud keepExteriorSamples(const PointCloud& samples, const RayCaster& target_only, int directions,
                               float escape_distance) {
  const auto dirs = fibonacciSphere(std::max(directions, 6));
  // Start each ray a hair off the surface so it does not hit its own triangle.
  const float offset = escape_distance * 1e-5f;
  std::vector<Eigen::Vector3f> origins, ray_dirs;
  origins.reserve(samples.size() * dirs.size());
  ray_dirs.reserve(samples.size() * dirs.size());
  for (const auto& p : samples)
    for (const auto& d : dirs) {
      origins.push_back(p + offset * d);
      ray_dirs.push_back(d);
    }
  std::vector<RayHit> hits;
  target_only.castRays(origins, ray_dirs, escape_distance, &hits);
  PointCloud kept;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    bool escapes = false;
    for (std::size_t k = 0; k < dirs.size() && !escapes; ++k)
      escapes = std::isinf(hits[i * dirs.size() + k].distance);
    if (escapes) kept.push_back(samples[i]);
  }
  return kept;
}

}  // namespace mapnbv
