#include "mapnbv/planning/frontier.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"

namespace mapnbv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kKeyMin = -32768, kKeyMax = 32767;  // voxel index range of an OctoMap of depth 16

// Voxel indices j (OctoMap key - key of 0.0) whose centre (j + 0.5) * res lies in a box.
struct IndexBox {
  int lo[3] = {0, 0, 0};
  int hi[3] = {-1, -1, -1};
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
  bool contains(const int j[3]) const {
    return j[0] >= lo[0] && j[0] <= hi[0] && j[1] >= lo[1] && j[1] <= hi[1] && j[2] >= lo[2] && j[2] <= hi[2];
  }
  std::size_t size(int axis) const { return static_cast<std::size_t>(hi[axis] - lo[axis] + 1); }
};

IndexBox indexBoxOf(const Eigen::AlignedBox3d& region, double res) {
  IndexBox b;
  if (region.isEmpty() || !region.min().allFinite() || !region.max().allFinite()) return b;
  for (int i = 0; i < 3; ++i) {
    // Small tolerance so a centre exactly on the boundary counts as inside despite rounding.
    const double lo = std::ceil(region.min()[i] / res - 0.5 - 1e-9);
    const double hi = std::floor(region.max()[i] / res - 0.5 + 1e-9);
    b.lo[i] = static_cast<int>(std::max<double>(lo, kKeyMin));
    b.hi[i] = static_cast<int>(std::min<double>(hi, kKeyMax));
  }
  return b;
}

Eigen::Vector3d centreOf(const PointCloud& observed, const char* what) {
  if (observed.empty()) throw InputError(what, "is empty: the frontier baseline needs an observed target");
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : observed) c += p.cast<double>();
  return c / static_cast<double>(observed.size());
}

// Slab clip of the ray o + t d, t in [*t0, *t1], against [lo, hi]; false if it misses.
bool clipToBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
               const Eigen::Vector3d& hi, double* t0, double* t1) {
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (o[i] < lo[i] || o[i] > hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - o[i]) / d[i], tb = (hi[i] - o[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    *t0 = std::max(*t0, ta);
    *t1 = std::min(*t1, tb);
    if (*t0 > *t1) return false;
  }
  return true;
}

// Distinct voxels of an index box: a bit set when the box is small enough, else sorted keys.
class VoxelSet {
 public:
  explicit VoxelSet(const IndexBox& box) : box_(box) {
    nx_ = box.size(0);
    ny_ = box.size(1);
    const double n = static_cast<double>(nx_) * static_cast<double>(ny_) * static_cast<double>(box.size(2));
    if (n <= static_cast<double>(std::size_t{1} << 26)) bits_.assign((static_cast<std::size_t>(n) + 63) / 64, 0);
    else use_bits_ = false;
  }
  void insert(const int j[3]) {
    if (use_bits_) {
      const std::size_t idx = (static_cast<std::size_t>(j[2] - box_.lo[2]) * ny_ + static_cast<std::size_t>(j[1] - box_.lo[1])) * nx_ +
                              static_cast<std::size_t>(j[0] - box_.lo[0]);
      std::uint64_t& w = bits_[idx >> 6];
      const std::uint64_t m = std::uint64_t{1} << (idx & 63);
      if (!(w & m)) {
        w |= m;
        ++count_;
      }
    } else {
      keys_.push_back(pack(j));
    }
  }
  std::size_t count() {
    if (use_bits_) return count_;
    std::sort(keys_.begin(), keys_.end());
    return static_cast<std::size_t>(std::unique(keys_.begin(), keys_.end()) - keys_.begin());
  }

 private:
  static std::uint64_t pack(const int j[3]) {
    return (static_cast<std::uint64_t>(j[2] - kKeyMin) << 32) | (static_cast<std::uint64_t>(j[1] - kKeyMin) << 16) |
           static_cast<std::uint64_t>(j[0] - kKeyMin);
  }
  IndexBox box_;
  std::size_t nx_ = 0, ny_ = 0;
  bool use_bits_ = true;
  std::vector<std::uint64_t> bits_;
  std::size_t count_ = 0;
  std::vector<std::uint64_t> keys_;
};

}  // namespace

FrontierConfig FrontierConfig::fromConfig(ConfigReader& r) {
  FrontierConfig c;
  r.get("region_margin", &c.region_margin);
  r.get("sphere_radius_factor", &c.sphere_radius_factor);
  r.get("min_sphere_radius", &c.min_sphere_radius);
  r.get("azimuth_step_deg", &c.azimuth_step_deg);
  r.get("elevations_deg", &c.elevations_deg);
  r.get("min_height", &c.min_height);
  r.get("ground_height", &c.ground_height);
  r.get("min_separation", &c.min_separation);
  r.get("ray_subsample", &c.ray_subsample);
  r.get("pitch_to_centre", &c.pitch_to_centre);
  r.checkNonNegative("region_margin", c.region_margin);
  r.checkPositive("sphere_radius_factor", c.sphere_radius_factor);
  r.checkPositive("min_sphere_radius", c.min_sphere_radius);
  if (!(c.azimuth_step_deg > 0.0 && c.azimuth_step_deg <= 360.0))
    r.fail("azimuth_step_deg", "expected a step in (0, 360] degrees, got " + std::to_string(c.azimuth_step_deg));
  if (c.elevations_deg.empty()) r.fail("elevations_deg", "expected at least one elevation");
  for (std::size_t i = 0; i < c.elevations_deg.size(); ++i)
    if (!(c.elevations_deg[i] > -90.0 && c.elevations_deg[i] < 90.0))
      r.fail("elevations_deg[" + std::to_string(i) + "]",
             "expected an elevation in (-90, 90) degrees, got " + std::to_string(c.elevations_deg[i]));
  r.checkNonNegative("min_height", c.min_height);
  r.checkRange("ray_subsample", c.ray_subsample, 1, 4096);
  return c;
}

FrontierGeometry frontierGeometry(const PointCloud& observed, const FrontierConfig& c) {
  FrontierGeometry g;
  g.centre = centreOf(observed, "observed target cloud");
  double d_max = 0.0;
  g.region.setEmpty();
  for (const auto& p : observed) {
    const Eigen::Vector3d q = p.cast<double>();
    d_max = std::max(d_max, (q - g.centre).norm());
    g.region.extend(q);
  }
  const Eigen::Vector3d m = Eigen::Vector3d::Constant(std::max(0.0, c.region_margin));
  g.region = Eigen::AlignedBox3d(g.region.min() - m, g.region.max() + m);
  g.sphere_radius = std::max(c.min_sphere_radius, c.sphere_radius_factor * d_max);
  g.min_separation = c.effectiveMinSeparation(g.sphere_radius);
  return g;
}

std::vector<Eigen::Vector3d> extractFrontierVoxels(const SceneOccupancy& map, const Eigen::AlignedBox3d& region) {
  const octomap::OcTree& tree = map.tree();
  const double res = tree.getResolution();
  const IndexBox box = indexBoxOf(region, res);
  std::vector<Eigen::Vector3d> out;
  if (box.empty() || tree.size() == 0) return out;
  const int offset = tree.coordToKey(0.0);
  const int depth = static_cast<int>(tree.getTreeDepth());
  octomap::OcTreeKey kmin, kmax;
  for (int i = 0; i < 3; ++i) {
    kmin[i] = static_cast<octomap::key_type>(box.lo[i] + offset);
    kmax[i] = static_cast<octomap::key_type>(box.hi[i] + offset);
  }
  auto unknown = [&](int jx, int jy, int jz) {
    if (jx < kKeyMin || jx > kKeyMax || jy < kKeyMin || jy > kKeyMax || jz < kKeyMin || jz > kKeyMax) return false;
    const octomap::OcTreeKey k(static_cast<octomap::key_type>(jx + offset), static_cast<octomap::key_type>(jy + offset),
                               static_cast<octomap::key_type>(jz + offset));
    return tree.search(k) == nullptr;
  };
  std::vector<std::uint64_t> keys;
  for (auto it = tree.begin_leafs_bbx(kmin, kmax), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (tree.isNodeOccupied(*it)) continue;
    // A pruned leaf covers n^3 finest voxels; only those on its faces can touch unknown space.
    const int n = 1 << (depth - static_cast<int>(it.getDepth()));
    const octomap::OcTreeKey base = it.getIndexKey();
    int b[3], e[3], lo[3], hi[3];
    bool overlap = true;
    for (int i = 0; i < 3; ++i) {
      b[i] = static_cast<int>(base[i]) - offset;
      e[i] = b[i] + n - 1;
      lo[i] = std::max(b[i], box.lo[i]);
      hi[i] = std::min(e[i], box.hi[i]);
      overlap = overlap && lo[i] <= hi[i];
    }
    if (!overlap) continue;
    for (int jz = lo[2]; jz <= hi[2]; ++jz) {
      for (int jy = lo[1]; jy <= hi[1]; ++jy) {
        const bool side = jz == b[2] || jz == e[2] || jy == b[1] || jy == e[1];
        for (int jx = lo[0]; jx <= hi[0];) {
          const bool is_frontier = (jx == b[0] && unknown(jx - 1, jy, jz)) || (jx == e[0] && unknown(jx + 1, jy, jz)) ||
                                   (jy == b[1] && unknown(jx, jy - 1, jz)) || (jy == e[1] && unknown(jx, jy + 1, jz)) ||
                                   (jz == b[2] && unknown(jx, jy, jz - 1)) || (jz == e[2] && unknown(jx, jy, jz + 1));
          if (is_frontier)
            keys.push_back((static_cast<std::uint64_t>(jz - kKeyMin) << 32) |
                           (static_cast<std::uint64_t>(jy - kKeyMin) << 16) | static_cast<std::uint64_t>(jx - kKeyMin));
          // Inside the leaf's x extent only its two x faces matter unless this row is on a side.
          if (!side && jx < e[0] && jx >= b[0]) jx = std::max(jx + 1, std::min(e[0], hi[0] + 1));
          else ++jx;
        }
      }
    }
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  out.reserve(keys.size());
  for (const std::uint64_t k : keys) {
    const int j[3] = {static_cast<int>(k & 0xffff) + kKeyMin, static_cast<int>((k >> 16) & 0xffff) + kKeyMin,
                      static_cast<int>((k >> 32) & 0xffff) + kKeyMin};
    out.emplace_back((j[0] + 0.5) * res, (j[1] + 0.5) * res, (j[2] + 0.5) * res);
  }
  return out;
}

std::vector<CandidateView> frontierCandidateViews(const PointCloud& observed, const FrontierConfig& c) {
  const FrontierGeometry g = frontierGeometry(observed, c);
  const int steps = std::max(1, static_cast<int>(std::lround(360.0 / c.azimuth_step_deg)));
  std::vector<CandidateView> views;
  views.reserve(c.elevations_deg.size() * steps);
  for (const double elevation_deg : c.elevations_deg) {
    const double el = elevation_deg * M_PI / 180.0;
    for (int k = 0; k < steps; ++k) {
      const double az = 2.0 * M_PI * k / steps;
      CandidateView v;
      v.position = g.centre + g.sphere_radius * Eigen::Vector3d(std::cos(el) * std::cos(az),
                                                                std::cos(el) * std::sin(az), std::sin(el));
      if (v.position.z() < c.ground_height + c.min_height) continue;
      v.yaw = yawFacing(v.position, g.centre);
      if (c.pitch_to_centre) {
        const Eigen::Vector3d d = g.centre - v.position;
        v.pitch = std::atan2(-d.z(), d.head<2>().norm());  // > 0 looks down
      }
      views.push_back(v);
    }
  }
  return views;
}

FrontierScore scoreFrontierView(const SceneOccupancy& map, const CameraModel& camera, const Transform& T_world_camera,
                                const Eigen::AlignedBox3d& region, const std::vector<Eigen::Vector3d>& frontiers,
                                int ray_subsample) {
  if (ray_subsample < 1) throw std::invalid_argument("scoreFrontierView: ray_subsample must be >= 1");
  FrontierScore score;
  const octomap::OcTree& tree = map.tree();
  const double res = tree.getResolution();
  const IndexBox box = indexBoxOf(region, res);
  if (box.empty()) return score;
  const int offset = tree.coordToKey(0.0);
  // Clip rays to the extent of the region's voxels (a voxel counts when its centre is inside).
  const Eigen::Vector3d clip_lo(box.lo[0] * res, box.lo[1] * res, box.lo[2] * res);
  const Eigen::Vector3d clip_hi((box.hi[0] + 1) * res, (box.hi[1] + 1) * res, (box.hi[2] + 1) * res);
  const int sub = ray_subsample;
  const int nu = (camera.width() + sub - 1) / sub, nv = (camera.height() + sub - 1) / sub;
  std::vector<double> zbuf(static_cast<std::size_t>(nu) * nv, kInf);  // depth of the first occupied voxel
  VoxelSet seen(box);
  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d o = T_world_camera.translation();
  const double min_range = camera.minRange(), max_range = camera.maxRange();
  int j0[3];
  for (int i = 0; i < 3; ++i) j0[i] = static_cast<int>(std::floor(o[i] / res));
  const bool origin_in_map = j0[0] >= kKeyMin && j0[0] <= kKeyMax && j0[1] >= kKeyMin && j0[1] <= kKeyMax &&
                             j0[2] >= kKeyMin && j0[2] <= kKeyMax;
  if (!origin_in_map) return score;

  for (int iv = 0; iv < nv; ++iv) {
    for (int iu = 0; iu < nu; ++iu) {
      const int u = std::min(iu * sub + sub / 2, camera.width() - 1);
      const int v = std::min(iv * sub + sub / 2, camera.height() - 1);
      // Parameter t is the depth (optical z): d has unit z component in the camera frame.
      const Eigen::Vector3d d = R * camera.pixelRay(u, v).cast<double>();
      double t0 = 0.0, t_end = max_range;
      if (!clipToBox(o, d, clip_lo, clip_hi, &t0, &t_end)) continue;  // never reaches the region
      // Amanatides-Woo traversal from the camera, in voxel indices.
      int j[3] = {j0[0], j0[1], j0[2]}, step[3];
      double t_max[3], t_delta[3];
      for (int i = 0; i < 3; ++i) {
        if (d[i] > 0.0) {
          step[i] = 1;
          t_max[i] = ((j[i] + 1) * res - o[i]) / d[i];
          t_delta[i] = res / d[i];
        } else if (d[i] < 0.0) {
          step[i] = -1;
          t_max[i] = (j[i] * res - o[i]) / d[i];
          t_delta[i] = -res / d[i];
        } else {
          step[i] = 0;
          t_max[i] = kInf;
          t_delta[i] = kInf;
        }
      }
      double t_entry = 0.0;
      while (true) {
        const int a = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
        const double t_exit = t_max[a];
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(j[0] + offset),
                                     static_cast<octomap::key_type>(j[1] + offset),
                                     static_cast<octomap::key_type>(j[2] + offset));
        const octomap::OcTreeNode* node = tree.search(key);
        if (node) {
          if (tree.isNodeOccupied(node)) {
            zbuf[static_cast<std::size_t>(iv) * nu + iu] = t_entry;
            break;
          }
        } else if (t_exit > min_range && box.contains(j)) {
          seen.insert(j);
        }
        if (t_exit > t_end) break;
        j[a] += step[a];
        if (j[a] < kKeyMin || j[a] > kKeyMax) break;
        t_entry = t_exit;
        t_max[a] += t_delta[a];
      }
    }
  }
  score.unknown_seen = seen.count();

  const Transform T_camera_world = T_world_camera.inverse();
  for (const auto& f : frontiers) {
    const Eigen::Vector3d pc = T_camera_world * f;
    if (!camera.inView(pc.cast<float>())) continue;
    double u, v;
    camera.project(pc.cast<float>(), &u, &v);
    const int iu = std::clamp(static_cast<int>(u) / sub, 0, nu - 1);
    const int iv = std::clamp(static_cast<int>(v) / sub, 0, nv - 1);
    if (pc.z() < zbuf[static_cast<std::size_t>(iv) * nu + iu] + 0.5 * res) ++score.frontiers_in_view;
  }
  return score;
}

std::vector<int> rankFrontierCandidates(const std::vector<CandidateView>& views,
                                        const std::vector<FrontierScore>& scores,
                                        const std::vector<Eigen::Vector3d>& taken, double min_separation) {
  if (views.size() != scores.size())
    throw std::invalid_argument("rankFrontierCandidates: " + std::to_string(views.size()) + " views but " +
                                std::to_string(scores.size()) + " scores");
  std::vector<int> order;
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (scores[i].unknown_seen == 0) continue;
    bool too_close = false;
    if (min_separation > 0.0)
      for (const auto& p : taken)
        if ((views[i].position - p).norm() < min_separation) {
          too_close = true;
          break;
        }
    if (!too_close) order.push_back(static_cast<int>(i));
  }
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (scores[a].unknown_seen != scores[b].unknown_seen) return scores[a].unknown_seen > scores[b].unknown_seen;
    if (scores[a].frontiers_in_view != scores[b].frontiers_in_view)
      return scores[a].frontiers_in_view > scores[b].frontiers_in_view;
    return a < b;
  });
  return order;
}

}  // namespace mapnbv
