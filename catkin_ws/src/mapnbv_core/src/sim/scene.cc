#include "mapnbv/sim/scene.h"

#include <cmath>
#include <random>

#include "mapnbv/sim/surface_sampling.h"

namespace mapnbv {

SceneObjectConfig SceneObjectConfig::fromConfig(ConfigReader& r) {
  SceneObjectConfig c;
  r.require("mesh", &c.mesh);
  c.mesh = r.resolvePath(c.mesh);
  r.get("up_axis", &c.placement.up_axis);
  r.get("size", &c.placement.size);
  r.get("scale", &c.placement.scale);
  r.get("anchor", &c.placement.anchor);
  r.get("position", &c.placement.position);
  r.get("yaw_deg", &c.placement.yaw_deg);
  r.get("stretch", &c.placement.stretch);
  r.get("drop_objects", &c.load.drop_objects);  // e.g. [Wake, "Propeller*"]
  r.rejectUnknownKeys();
  r.checkOneOf("up_axis", c.placement.up_axis, {"x", "y", "z", "-x", "-y", "-z"});
  r.checkNonNegative("size", c.placement.size);
  r.checkPositive("scale", c.placement.scale);
  r.checkOneOf("anchor", c.placement.anchor, {"bottom_center", "center", "origin"});
  return c;
}

SceneConfig SceneConfig::fromConfig(ConfigReader& r) {
  SceneConfig c;
  if (!r.has("target")) r.fail("target", "required key is missing (the object to reconstruct: target: {mesh: ...})");
  ConfigReader t = r.child("target");
  c.target = SceneObjectConfig::fromConfig(t);
  for (auto& o : r.children("obstacles")) c.obstacles.push_back(SceneObjectConfig::fromConfig(o));
  ConfigReader sr = r.child("surroundings");
  SurroundingsConfig& su = c.surroundings;
  sr.get("walls", &su.walls);
  sr.get("wall_gap_of_size", &su.wall_gap_of_size);
  sr.get("wall_height_of_size", &su.wall_height_of_size);
  sr.get("wall_length_of_size", &su.wall_length_of_size);
  sr.get("trees", &su.trees);
  sr.get("tree_ring_of_size", &su.tree_ring_of_size);
  sr.get("tree_height_of_size", &su.tree_height_of_size);
  sr.get("tree_width_of_size", &su.tree_width_of_size);
  sr.rejectUnknownKeys();
  sr.checkRange("walls", su.walls, 0, 2);
  sr.checkRange("trees", su.trees, 0, 1000);
  sr.checkPositive("wall_gap_of_size", su.wall_gap_of_size);
  sr.checkPositive("wall_height_of_size", su.wall_height_of_size);
  sr.checkPositive("wall_length_of_size", su.wall_length_of_size);
  sr.checkPositive("tree_height_of_size", su.tree_height_of_size);
  sr.checkPositive("tree_width_of_size", su.tree_width_of_size);
  // Trees must stand clear of the target: beyond half its longest side (plus half a tree).
  if (su.trees > 0 && su.tree_ring_of_size <= 0.5 + su.tree_width_of_size)
    sr.fail("tree_ring_of_size", "must exceed 0.5 + tree_width_of_size (trees outside the target), got " +
                                     std::to_string(su.tree_ring_of_size));
  ConfigReader g = r.child("ground_plane");
  g.get("enabled", &c.ground_plane.enabled);
  g.get("height", &c.ground_plane.height);
  g.get("half_extent", &c.ground_plane.half_extent);
  g.rejectUnknownKeys();
  g.checkPositive("half_extent", c.ground_plane.half_extent);
  r.rejectUnknownKeys();
  return c;
}

namespace {
TriangleMesh loadPlaced(const SceneObjectConfig& c, const std::string& name) {
  TriangleMesh m = loadMesh(c.mesh, c.load);
  placeMesh(c.placement, name + " (" + c.mesh + ")", &m);
  return m;
}

// An axis-aligned box, faces counter-clockwise seen from outside (outward normals).
TriangleMesh boxMesh(const Eigen::AlignedBox3f& b) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({(i & 1) ? b.max().x() : b.min().x(), (i & 2) ? b.max().y() : b.min().y(),
                          (i & 4) ? b.max().z() : b.min().z()});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},   // -z, +z
                 {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},   // -y, +y
                 {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};  // -x, +x
  return m;
}

// Walls and trees of `s` around the target's box `t` (surroundings: scene.h), on `ground`.
std::vector<TriangleMesh> surroundingsMeshes(const SurroundingsConfig& s, const Eigen::AlignedBox3f& t, float ground,
                                             std::uint64_t seed) {
  std::vector<TriangleMesh> out;
  const float size = t.sizes().maxCoeff();
  const Eigen::Vector3f c = t.center();
  // The long horizontal side along x or y; walls face it across the short side.
  const int along = t.sizes().x() >= t.sizes().y() ? 0 : 1, across = 1 - along;
  const float thick = 0.02f * size, half_len = 0.5f * static_cast<float>(s.wall_length_of_size) * size;
  const float top = ground + static_cast<float>(s.wall_height_of_size) * size;
  for (int k = 0; k < s.walls; ++k) {
    const float side = k == 0 ? 1.f : -1.f;
    const float inner = c[across] + side * (0.5f * t.sizes()[across] + static_cast<float>(s.wall_gap_of_size) * size);
    Eigen::Vector3f lo, hi;
    lo[along] = c[along] - half_len;
    hi[along] = c[along] + half_len;
    lo[across] = std::min(inner, inner + side * thick);
    hi[across] = std::max(inner, inner + side * thick);
    lo.z() = ground;
    hi.z() = top;
    out.push_back(boxMesh(Eigen::AlignedBox3f(lo, hi)));
  }
  std::mt19937_64 rng(seed * 7919ULL + 17ULL);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);
  const float r = static_cast<float>(s.tree_ring_of_size) * size, w = 0.5f * static_cast<float>(s.tree_width_of_size) * size;
  for (int k = 0; k < s.trees; ++k) {
    const double a = 2.0 * M_PI * (k + jitter(rng)) / s.trees;
    const Eigen::Vector3f p(c.x() + r * static_cast<float>(std::cos(a)), c.y() + r * static_cast<float>(std::sin(a)), ground);
    out.push_back(boxMesh(Eigen::AlignedBox3f(Eigen::Vector3f(p.x() - w, p.y() - w, ground),
                                              Eigen::Vector3f(p.x() + w, p.y() + w,
                                                              ground + static_cast<float>(s.tree_height_of_size) * size))));
  }
  return out;
}

TriangleMesh groundMesh(const GroundPlaneConfig& g, const Eigen::Vector3f& centre) {
  TriangleMesh m;
  const float e = static_cast<float>(g.half_extent), z = static_cast<float>(g.height);
  m.vertices = {{centre.x() - e, centre.y() - e, z}, {centre.x() + e, centre.y() - e, z},
                {centre.x() + e, centre.y() + e, z}, {centre.x() - e, centre.y() + e, z}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};  // counter-clockwise seen from above: normal +z
  return m;
}
}  // namespace

Scene::Scene(const SceneConfig& config, std::uint64_t seed) {
  target_mesh_ = loadPlaced(config.target, "target");
  target_bounds_ = target_mesh_.bounds();
  all_.addMesh(target_mesh_, Label::kTarget);
  for (std::size_t i = 0; i < config.obstacles.size(); ++i) {
    obstacle_meshes_.push_back(loadPlaced(config.obstacles[i], "obstacles[" + std::to_string(i) + "]"));
    all_.addMesh(obstacle_meshes_.back(), Label::kObstacle);
  }
  // Walls and trees stand on the ground (or on the target's base without one).
  const float ground = config.ground_plane.enabled ? static_cast<float>(config.ground_plane.height) : target_bounds_.min().z();
  for (TriangleMesh& m : surroundingsMeshes(config.surroundings, target_bounds_, ground, seed)) {
    obstacle_meshes_.push_back(std::move(m));
    all_.addMesh(obstacle_meshes_.back(), Label::kObstacle);
  }
  if (config.ground_plane.enabled) all_.addMesh(groundMesh(config.ground_plane, target_bounds_.center()), Label::kGround);
  all_.commit();

  const GroundTruthConfig& gt = config.ground_truth;
  PointCloud samples;
  if (gt.exterior_only) {
    // Oversample, drop buried samples, keep the requested count.
    samples = sampleSurface(target_mesh_, gt.samples * 2, seed);
    RayCaster target_only;
    target_only.addMesh(target_mesh_, Label::kTarget);
    target_only.commit();
    samples = keepExteriorSamples(samples, target_only, gt.exterior_directions,
                                  static_cast<float>(4.0 * targetSize()));
    if (static_cast<int>(samples.size()) > gt.samples) samples.resize(gt.samples);
  } else {
    samples = sampleSurface(target_mesh_, gt.samples, seed);
  }
  ground_truth_ = std::move(samples);
}

double Scene::targetSize() const { return target_bounds_.sizes().maxCoeff(); }

bool Scene::insideGeometry(const Eigen::Vector3d& p) const {
  // A point is enclosed when rays in every direction hit a face from its back side.
  static const std::vector<Eigen::Vector3f> dirs = [] {
    std::vector<Eigen::Vector3f> d;
    for (int i = 0; i < 26; ++i) {
      const int x = i % 3 - 1, y = (i / 3) % 3 - 1, z = i / 9 - 1;
      if (x == 0 && y == 0 && z == 0) continue;
      d.push_back(Eigen::Vector3f(x + 0.013f, y + 0.007f, z + 0.011f).normalized());
    }
    return d;
  }();
  std::vector<Eigen::Vector3f> origins(dirs.size(), p.cast<float>());
  std::vector<RayHit> hits;
  all_.castRays(origins, dirs, std::numeric_limits<float>::infinity(), &hits);
  int back = 0;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (std::isinf(hits[i].distance)) return false;  // escapes: outside
    // Outward normal along the ray: we hit the face from inside.
    if (hits[i].normal.dot(dirs[i]) > 0.f) ++back;
  }
  return back * 10 >= static_cast<int>(hits.size()) * 8;  // >= 80%: tolerate imperfect meshes
}

bool Scene::segmentBlocked(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const Eigen::Vector3f d = (b - a).cast<float>();
  if (d.norm() <= 0.f) return false;
  std::vector<RayHit> hits;
  all_.castRays({a.cast<float>()}, {d}, 1.0f, &hits);
  return !std::isinf(hits[0].distance);
}

}  // namespace mapnbv
