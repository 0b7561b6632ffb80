#include "mapnbv/completion/partial_views.h"

#include <algorithm>
#include <cmath>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"

namespace mapnbv {

namespace {

// An occluder in front of the object hides an elliptic patch of the image (what it covers is
// not the object, so segmentation drops it): the object loses a connected piece of the view.
void occlude(DepthImage* depth, const DepthFaults& f, Rng& rng) {
  const int count = rng.integer(1, 3);
  const double w = depth->width, h = depth->height;
  for (int k = 0; k < count; ++k) {
    const double area = rng.uniform(0.02, f.occluder_max_area) * w * h;
    const double aspect = rng.uniform(0.3, 3.0);
    const double a = std::sqrt(area * aspect / M_PI), b = std::sqrt(area / (aspect * M_PI));
    const double cu = rng.uniform(0.0, w), cv = rng.uniform(0.0, h);
    for (int v = std::max(0, static_cast<int>(cv - b)); v < std::min(depth->height, static_cast<int>(cv + b) + 1); ++v)
      for (int u = std::max(0, static_cast<int>(cu - a)); u < std::min(depth->width, static_cast<int>(cu + a) + 1); ++u) {
        const double du = (u + 0.5 - cu) / a, dv = (v + 0.5 - cv) / b;
        if (du * du + dv * dv <= 1.0) depth->at(u, v) = std::numeric_limits<float>::quiet_NaN();
      }
  }
}

}  // namespace

std::vector<SegmentedFrame> observeViews(const Scene& scene, const CameraModel& camera,
                                         const std::vector<Transform>& cameras, const DepthFaults& f,
                                         double object_size, Rng& rng) {
  if (!(object_size > 0.0)) throw InputError("object_size", "expected a positive object size");
  SegmentationConfig seg;
  seg.use_labels = true;
  seg.max_range = camera.maxRange();
  std::vector<SegmentedFrame> frames;
  DepthImage depth;
  LabelImage labels;
  for (const Transform& T : cameras) {
    scene.rayCaster().render(camera, T, &depth, &labels, 1);
    for (auto& z : depth.data) {
      if (!std::isfinite(z)) continue;
      if (f.dropout > 0.0 && rng.chance(f.dropout)) {
        z = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const double r = z / object_size;
      const double sigma = object_size * (f.noise_stddev + f.noise_quadratic * r * r);
      if (sigma > 0.0) z += static_cast<float>(sigma * rng.normal());
    }
    if (f.occluder_prob > 0.0 && rng.chance(f.occluder_prob)) occlude(&depth, f, rng);
    frames.push_back(segmentDepth(camera, depth, &labels, T, seg));
  }
  return frames;
}

Transform cameraPose(const Eigen::Vector3d& position, double yaw, double pitch) {
  Transform t = poseFromXYZYaw(position, yaw, pitch);
  t.linear() = t.linear() * opticalToBodyRotation();
  return t;
}

Transform cameraPose(const CandidateView& view, double mount_pitch) {
  Transform T_base_camera = Transform::Identity();
  T_base_camera.linear() = Eigen::AngleAxisd(mount_pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * opticalToBodyRotation();
  return view.pose() * T_base_camera;
}

const char* viewPatternName(ViewPattern p) {
  switch (p) {
    case ViewPattern::kOne: return "1 view";
    case ViewPattern::kAdjacent: return "2 adjacent";
    case ViewPattern::kOpposite: return "2 opposite";
    case ViewPattern::kSpread3: return "3 spread";
    case ViewPattern::kMany: return "4-8 views";
  }
  return "?";
}

std::vector<ViewPattern> allViewPatterns() {
  return {ViewPattern::kOne, ViewPattern::kAdjacent, ViewPattern::kOpposite, ViewPattern::kSpread3, ViewPattern::kMany};
}

std::vector<int> pickViews(const std::vector<CandidateView>& c, ViewPattern pattern, Rng& rng) {
  if (c.empty()) throw InputError("view space", "has no candidate views to observe from");
  const int n = static_cast<int>(c.size());
  const int first = rng.integer(0, n - 1);
  if (pattern == ViewPattern::kOne) return {first};
  if (pattern == ViewPattern::kMany) {
    std::vector<int> all(n);
    for (int i = 0; i < n; ++i) all[i] = i;
    const int k = std::min(n, rng.integer(4, 8));
    for (int i = 0; i < k; ++i) std::swap(all[i], all[rng.integer(i, n - 1)]);
    all.resize(k);
    return all;
  }
  // Views on the first view's ring (the candidates at its height and pitch), by azimuth from it.
  const CandidateView& f = c[first];
  std::vector<std::pair<double, int>> ring;  // azimuth offset from the first view, index
  for (int i = 0; i < n; ++i) {
    if (std::abs(c[i].position.z() - f.position.z()) > 1e-6 || std::abs(c[i].pitch - f.pitch) > 1e-6) continue;
    double d = wrapAngle(c[i].yaw - f.yaw);
    if (d < 0) d += 2 * M_PI;
    ring.push_back({d, i});
  }
  std::sort(ring.begin(), ring.end());
  auto nearest = [&](double offset) {
    int best = ring.front().second;
    double err = 1e9;
    for (const auto& r : ring) {
      const double e = std::abs(wrapAngle(r.first - offset));
      if (e < err) err = e, best = r.second;
    }
    return best;
  };
  std::vector<int> out{first};
  const std::vector<double> offsets = pattern == ViewPattern::kAdjacent ? std::vector<double>{ring.size() > 1 ? ring[1].first : 0.0}
                                      : pattern == ViewPattern::kOpposite ? std::vector<double>{M_PI}
                                                                           : std::vector<double>{2 * M_PI / 3, 4 * M_PI / 3};
  for (double o : offsets) {
    const int k = nearest(o);
    if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  }
  return out;
}

std::vector<Transform> sampleTrainingViews(const Eigen::AlignedBox3f& box, const TrainingViewConfig& c, Rng& rng,
                                           std::string* pattern) {
  const Eigen::Vector3d centre = box.center().cast<double>();
  const double size = box.sizes().maxCoeff();
  const double half_diag = 0.5 * box.sizes().cast<double>().norm();
  const int n = rng.integer(c.views_min, c.views_max);
  const double total = c.clustered_weight + c.opposite_weight + c.spread_weight + c.random_weight;
  double pick = rng.uniform(0.0, total);
  std::string p = (pick -= c.clustered_weight) < 0 ? "clustered"
                  : (pick -= c.opposite_weight) < 0 ? "opposite"
                  : (pick -= c.spread_weight) < 0  ? "spread"
                                                   : "random";
  const bool pitched = rng.chance(c.pitched_prob);
  const double base = rng.uniform(-M_PI, M_PI);
  const double cluster = c.cluster_deg * M_PI / 180.0;
  std::vector<Transform> out;
  for (int v = 0; v < n; ++v) {
    double az = base;
    if (p == "clustered") az = base + rng.uniform(-cluster, cluster);
    else if (p == "opposite") az = base + (v % 2) * M_PI + rng.uniform(-0.15, 0.15);
    else if (p == "spread") az = base + 2 * M_PI * v / n + rng.uniform(-0.2, 0.2);
    else az = rng.uniform(-M_PI, M_PI);
    const double dist = rng.uniform(c.distance_min, c.distance_max) * half_diag + c.distance_margin * size;
    Eigen::Vector3d pos;
    if (rng.chance(c.cap_prob)) {
      // From above: a ring over the top, or straight above, looking down at the centre.
      const double r = rng.uniform(0.0, 0.8) * dist;
      pos = centre + Eigen::Vector3d(r * std::cos(az), r * std::sin(az), 0.0);
      pos.z() = box.max().z() + rng.uniform(0.4, 1.0) * dist;
    } else {
      pos = centre + dist * Eigen::Vector3d(std::cos(az), std::sin(az), 0.0);
      pos.z() = rng.uniform(box.min().z(), box.max().z() + 0.25 * box.sizes().z());
    }
    const Eigen::Vector3d to = centre - pos;
    const double horizontal = to.head<2>().norm();
    const double yaw = horizontal > 1e-9 ? std::atan2(to.y(), to.x()) : az + M_PI;
    const bool from_above = pos.z() > box.max().z() + 1e-9 && horizontal < dist;
    double pitch = (pitched || from_above) ? std::atan2(-to.z(), std::max(horizontal, 1e-9)) : 0.0;
    pitch = std::clamp(pitch, -M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
    out.push_back(cameraPose(pos, yaw, pitch));
  }
  if (pattern) *pattern = p;
  return out;
}

}  // namespace mapnbv
