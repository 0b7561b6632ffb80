#include "mapnbv/planning/candidate_views.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <Eigen/Eigenvalues>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/registry.h"
#include "mapnbv/common/transforms.h"

namespace mapnbv {

Transform CandidateView::pose() const { return poseFromXYZYaw(position, yaw, pitch); }

CandidateViewConfig CandidateViewConfig::fromConfig(ConfigReader& r) {
  CandidateViewConfig c;
  r.get("type", &c.type);
  r.get("step_deg", &c.step_deg);
  std::vector<std::vector<double>> rings;
  r.get("rings", &rings);  // [[height_offset_of_z_range, radius_of_d_max], ...]
  if (r.has("rings")) {
    c.rings.clear();
    for (std::size_t i = 0; i < rings.size(); ++i) {
      if (rings[i].size() != 2 || !(rings[i][1] > 0.0))
        r.fail("rings[" + std::to_string(i) + "]", "expected [height_offset_of_z_range, radius_of_d_max > 0]");
      c.rings.push_back({rings[i][0], rings[i][1]});
    }
    if (c.rings.empty()) r.fail("rings", "expected at least one ring");
  }
  r.get("cap_height_of_d_max", &c.cap_height_of_d_max);
  r.get("cap_radius_of_d_max", &c.cap_radius_of_d_max);
  r.get("cap_step_deg", &c.cap_step_deg);
  r.get("within_range_of_range", &c.within_range_of_range);
  r.checkRange("within_range_of_range", c.within_range_of_range, 0.0, 1.0);
  r.get("contour_beyond_range", &c.contour_beyond_range);
  r.checkPositive("contour_beyond_range", c.contour_beyond_range);
  r.get("standoff_of_d_max", &c.standoff_of_d_max);
  r.get("standoff_of_range", &c.standoff_of_range);
  r.get("overlap", &c.overlap);
  r.get("max_pitch_deg", &c.max_pitch_deg);
  r.get("safety_distance", &c.safety_distance);
  r.get("min_height", &c.min_height);
  r.get("ground_height", &c.ground_height);
  r.get("obstacle_clearance", &c.obstacle_clearance);
  r.get("extent_percentile", &c.extent_percentile);
  r.get("min_views_per_robot", &c.min_views_per_robot);
  r.checkRange("min_views_per_robot", c.min_views_per_robot, 0, 1000);
  if (!(c.extent_percentile > 0.5 && c.extent_percentile <= 1.0))
    r.fail("extent_percentile", "expected a fraction in (0.5, 1] (1: the paper's maximum)");
  if (!(c.step_deg > 0.0 && c.step_deg <= 360.0)) r.fail("step_deg", "expected a step in (0, 360] degrees");
  if (!(c.cap_step_deg > 0.0 && c.cap_step_deg <= 360.0)) r.fail("cap_step_deg", "expected a step in (0, 360] degrees");
  r.checkNonNegative("cap_height_of_d_max", c.cap_height_of_d_max);
  r.checkNonNegative("cap_radius_of_d_max", c.cap_radius_of_d_max);
  r.checkPositive("standoff_of_d_max", c.standoff_of_d_max);
  if (!(c.standoff_of_range > 0.0 && c.standoff_of_range <= 1.0))
    r.fail("standoff_of_range", "expected a fraction of the camera's range in (0, 1]");
  if (!(c.overlap >= 0.0 && c.overlap < 1.0)) r.fail("overlap", "expected a fraction in [0, 1)");
  r.checkRange("max_pitch_deg", c.max_pitch_deg, 0.0, 90.0);
  r.checkNonNegative("safety_distance", c.safety_distance);
  r.checkNonNegative("obstacle_clearance", c.obstacle_clearance);
  r.checkOneOf("type", c.type, viewSpaceTypes());
  return c;
}

void CandidateViewConfig::forCamera(const CameraConfig& camera) {
  const CameraModel model = CameraModel::fromConfig(camera);
  camera_hfov = model.horizontalFov();
  camera_vfov = model.verticalFov();
  camera_max_range = model.maxRange();
}

namespace {

// What every view space places its views by.
struct ObjectFrame {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double zmin = 0.0, zmax = 0.0, d_max = 0.0;
  double r_horizontal = 0.0;  // horizontal distance from the centre (at the quantile)
  Eigen::Vector2d axis_major = Eigen::Vector2d::UnitX(), axis_minor = Eigen::Vector2d::UnitY();
  double half_major = 0.0, half_minor = 0.0;  // footprint half-extents along the axes
  Eigen::Vector2d footprint_centre = Eigen::Vector2d::Zero();
  const PointCloud* points = nullptr;  // the predicted cloud the frame is of
};

// The (1 - q)- and q-quantiles of v (q = 1: minimum and maximum); v is reordered.
std::pair<double, double> range(std::vector<double>& v, double q) {
  const std::size_t hi = std::min(v.size() - 1, static_cast<std::size_t>(std::floor(q * (v.size() - 1) + 0.5)));
  std::nth_element(v.begin(), v.begin() + hi, v.end());
  const double top = v[hi];
  std::nth_element(v.begin(), v.begin() + (v.size() - 1 - hi), v.end());
  return {v[v.size() - 1 - hi], top};
}

// Extents are taken at the `q` quantile (and 1 - q for minima): a few stray predicted points
// then do not move the rings far out (q = 1: the paper's maximum).
ObjectFrame objectFrame(const PointCloud& predicted, double q) {
  ObjectFrame f;
  for (const auto& p : predicted) f.centre += p.cast<double>();
  f.centre /= static_cast<double>(predicted.size());
  std::vector<double> dist, z, u0, u1, horizontal;
  dist.reserve(predicted.size());
  horizontal.reserve(predicted.size());
  z.reserve(predicted.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : predicted) {
    dist.push_back((p.cast<double>() - f.centre).norm());
    horizontal.push_back((p.head<2>().cast<double>() - f.centre.head<2>()).norm());
    z.push_back(p.z());
    const Eigen::Vector2d d = p.head<2>().cast<double>() - f.centre.head<2>();
    cov += d * d.transpose();
  }
  f.d_max = range(dist, q).second;
  f.r_horizontal = range(horizontal, q).second;
  std::tie(f.zmin, f.zmax) = range(z, q);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  f.axis_major = eig.eigenvectors().col(1).normalized();
  f.axis_minor = Eigen::Vector2d(-f.axis_major.y(), f.axis_major.x());
  for (const auto& p : predicted) {
    const Eigen::Vector2d d = p.head<2>().cast<double>() - f.centre.head<2>();
    u0.push_back(d.dot(f.axis_major));
    u1.push_back(d.dot(f.axis_minor));
  }
  double lo[2], hi[2];
  std::tie(lo[0], hi[0]) = range(u0, q);
  std::tie(lo[1], hi[1]) = range(u1, q);
  f.footprint_centre = f.centre.head<2>() + f.axis_major * 0.5 * (lo[0] + hi[0]) + f.axis_minor * 0.5 * (lo[1] + hi[1]);
  f.half_major = 0.5 * (hi[0] - lo[0]);
  f.half_minor = 0.5 * (hi[1] - lo[1]);
  f.points = &predicted;
  return f;
}

double pitchTowards(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double max_pitch) {
  const double horizontal = (to - from).head<2>().norm();
  const double pitch = std::atan2(from.z() - to.z(), horizontal);  // > 0: target below, look down
  return std::clamp(pitch, -max_pitch, max_pitch);
}

class ViewSpace {
 public:
  using Config = CandidateViewConfig;
  explicit ViewSpace(const CandidateViewConfig& c) : c_(c) {}
  virtual ~ViewSpace() = default;
  virtual std::vector<CandidateView> generate(const ObjectFrame& f) const = 0;
  // The view space whose views generate(f) returns: its own type, unless it hands over to another.
  virtual std::string placedBy(const ObjectFrame&) const { return c_.type; }

 protected:
  int steps(double step_deg) const { return std::max(1, static_cast<int>(std::lround(360.0 / step_deg))); }
  // Views per ring: the configured azimuth step, refined so that `num_rings` rings hold at
  // least min_views_per_robot views per team member (a large team still has views to spread).
  int perRing(int num_rings) const { return std::max(steps(c_.step_deg), teamShare(num_rings)); }
  // min_views_per_robot x team_size views over `num_rings` rings: each ring's share.
  int teamShare(int num_rings) const {
    const long wanted = static_cast<long>(c_.min_views_per_robot) * std::max(1, c_.team_size);
    return static_cast<int>((wanted + num_rings - 1) / std::max(1, num_rings));
  }
  // A distance from the object (`base`: how far its surface lies) bounded by the camera's reach.
  double withinReach(double distance, double base) const {
    if (!(c_.within_range_of_range > 0.0)) return distance;
    return std::min(distance, base + c_.within_range_of_range * c_.camera_max_range);
  }
  // The paper's circles; `pitched`: each view looks at the centre.
  std::vector<CandidateView> rings(const ObjectFrame& f, bool pitched) const {
    std::vector<CandidateView> views;
    const int n = perRing(static_cast<int>(c_.rings.size()));
    for (const auto& ring : c_.rings) {
      const double radius = withinReach(ring.radius_of_d_max * f.d_max, f.r_horizontal);
      const double z = f.centre.z() + ring.height_offset_of_z_range * (f.zmax - f.zmin);
      for (int k = 0; k < n; ++k) {
        const double az = 2.0 * M_PI * k / n;
        CandidateView v;
        v.position = Eigen::Vector3d(f.centre.x() + radius * std::cos(az), f.centre.y() + radius * std::sin(az), z);
        v.yaw = yawFacing(v.position, f.centre);
        if (pitched) v.pitch = pitchTowards(v.position, f.centre, c_.max_pitch_deg * M_PI / 180.0);
        views.push_back(v);
      }
    }
    return views;
  }
  // A ring above the object's top looking down at the centre, and one view straight above.
  std::vector<CandidateView> cap(const ObjectFrame& f) const {
    std::vector<CandidateView> views;
    const double z = f.zmax + withinReach(c_.cap_height_of_d_max * f.d_max, 0.0);
    const double radius = withinReach(c_.cap_radius_of_d_max * f.d_max, f.r_horizontal);
    const int n = steps(c_.cap_step_deg);
    for (int k = 0; radius > 0.0 && k < n; ++k) {
      const double az = 2.0 * M_PI * (k + 0.5) / n;
      CandidateView v;
      v.position = Eigen::Vector3d(f.centre.x() + radius * std::cos(az), f.centre.y() + radius * std::sin(az), z);
      v.yaw = yawFacing(v.position, f.centre);
      v.pitch = pitchTowards(v.position, f.centre, c_.max_pitch_deg * M_PI / 180.0);
      views.push_back(v);
    }
    CandidateView top;
    top.position = Eigen::Vector3d(f.centre.x(), f.centre.y(), z);
    top.yaw = std::atan2(f.axis_major.y(), f.axis_major.x());
    top.pitch = M_PI / 2;  // straight down
    views.push_back(top);
    return views;
  }
  // n views around the footprint's ellipse grown by `s`, at height z, equally spaced along its
  // perimeter, each facing the footprint's inward normal and pitched at the height `aim_z` of
  // the point s inward.
  std::vector<CandidateView> ellipseRing(const ObjectFrame& f, double s, int n, double z, double aim_z) const {
    const double a = f.half_major + s, b = f.half_minor + s;
    // Equal arc length: sample the ellipse finely and walk its perimeter.
    const int fine = 2048;
    std::vector<double> arc(fine + 1, 0.0);
    auto point = [&](double t) { return Eigen::Vector2d(a * std::cos(t), b * std::sin(t)); };
    for (int i = 1; i <= fine; ++i)
      arc[i] = arc[i - 1] + (point(2 * M_PI * i / fine) - point(2 * M_PI * (i - 1) / fine)).norm();
    std::vector<CandidateView> views;
    for (int k = 0; k < n; ++k) {
      const double target = arc[fine] * k / n;
      const int i = static_cast<int>(std::lower_bound(arc.begin(), arc.end(), target) - arc.begin());
      const double t = 2 * M_PI * std::min(i, fine) / fine;
      const Eigen::Vector2d local = point(t);
      const Eigen::Vector2d normal_in = -Eigen::Vector2d(std::cos(t) / a, std::sin(t) / b).normalized();
      CandidateView v;
      const Eigen::Vector2d xy = f.footprint_centre + f.axis_major * local.x() + f.axis_minor * local.y();
      v.position = Eigen::Vector3d(xy.x(), xy.y(), z);
      const Eigen::Vector2d dir = f.axis_major * normal_in.x() + f.axis_minor * normal_in.y();
      v.yaw = std::atan2(dir.y(), dir.x());
      const Eigen::Vector3d aim(xy.x() + dir.x() * s, xy.y() + dir.y() * s, aim_z);
      v.pitch = pitchTowards(v.position, aim, c_.max_pitch_deg * M_PI / 180.0);
      views.push_back(v);
    }
    return views;
  }
  CandidateViewConfig c_;
};

class PaperViewSpace : public ViewSpace {
 public:
  using ViewSpace::ViewSpace;
  std::vector<CandidateView> generate(const ObjectFrame& f) const override { return rings(f, false); }
};

class PitchedViewSpace : public ViewSpace {
 public:
  using ViewSpace::ViewSpace;
  std::vector<CandidateView> generate(const ObjectFrame& f) const override { return rings(f, true); }
};

class PitchedCapViewSpace : public ViewSpace {
 public:
  using ViewSpace::ViewSpace;
  std::vector<CandidateView> generate(const ObjectFrame& f) const override {
    auto views = rings(f, true);
    const auto top = cap(f);
    views.insert(views.end(), top.begin(), top.end());
    return views;
  }
};

// Ellipses around the footprint: a train or a ship is seen from a similar distance along its
// whole length instead of from 1.2-1.5 d_max off its centre.
class EllipseCapViewSpace : public ViewSpace {
 public:
  using ViewSpace::ViewSpace;
  std::vector<CandidateView> generate(const ObjectFrame& f) const override {
    std::vector<CandidateView> views;
    const double s = c_.standoff_of_d_max * f.d_max;
    const int n = perRing(static_cast<int>(c_.rings.size()));
    for (const auto& ring : c_.rings) {
      // Look at the object's mid-height where the view faces it.
      const auto r = ellipseRing(f, s, n, f.centre.z() + ring.height_offset_of_z_range * (f.zmax - f.zmin), f.centre.z());
      views.insert(views.end(), r.begin(), r.end());
    }
    const auto top = cap(f);
    views.insert(views.end(), top.begin(), top.end());
    return views;
  }
};

// Tiled by the camera's footprint at a stand-off within its range: the rings' image bands
// cover the object's height, the views along a ring its perimeter, the straight-down views its
// top, each with `overlap` shared between neighbours. Small objects get one ring and a few top
// views; a 250 m tower gets a stack of rings, a 300 m ship a long ring and a row of top views.
class StandoffViewSpace : public ViewSpace {
 public:
  static constexpr double kMaxTiledViews = 20000.0;  // a 300 m ship with a 25 m camera takes ~200
  // Views the tiling of f needs (rings x views per ring + top views), before the team's share.
  double tilingViews(const ObjectFrame& f) const {
    const Footprint t = footprint(f);
    if (!(t.s > 1e-6)) return 1.0;  // all points in one place
    return std::max(1.0, std::ceil((f.zmax - f.zmin) / t.up)) * std::ceil(t.perimeter / t.across) +
           std::max(1.0, std::ceil(2.0 * f.half_major / t.up)) * std::max(1.0, std::ceil(2.0 * f.half_minor / t.across));
  }
  using ViewSpace::ViewSpace;
  std::vector<CandidateView> generate(const ObjectFrame& f) const override {
    return tiled(f, [&](const Band& b) { return ellipseRing(f, b.standoff, b.ellipse_views, b.z, b.z); });
  }

 protected:
  // One band of level views, z +- half_band, at the stand-off from the object, `across` apart
  // along its ring: ellipse_views on the footprint's ellipse; at least min_views, the team's
  // share (no azimuth step: a contour is tiled by the image's width).
  struct Band {
    double standoff, across;
    int ellipse_views, min_views;
    double z, half_band;
  };
  // The stand-off s, the image footprint there less the overlap (across: horizontal field of
  // view; up: vertical), and the perimeter of the footprint's ellipse grown by s.
  struct Footprint {
    double s, across, up, perimeter;
  };
  Footprint footprint(const ObjectFrame& f) const {
    const double s = std::min(c_.standoff_of_d_max * f.d_max, c_.standoff_of_range * c_.camera_max_range);
    const double keep = 1.0 - c_.overlap;
    const double a = f.half_major + s, b = f.half_minor + s;
    return {s, 2.0 * s * std::tan(0.5 * c_.camera_hfov) * keep, 2.0 * s * std::tan(0.5 * c_.camera_vfov) * keep,
            M_PI * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)))};  // Ramanujan
  }
  // ring(band): the band's views.
  template <typename Ring>
  std::vector<CandidateView> tiled(const ObjectFrame& f, Ring ring) const {
    const Footprint t = footprint(f);
    const double s = t.s, across = t.across, up = t.up, perimeter = t.perimeter;
    const double height = f.zmax - f.zmin;
    // A prediction thousands of camera footprints across is no object (a stray or hostile cloud):
    // say so rather than tile it with millions of views.
    if (!(tilingViews(f) <= kMaxTiledViews))
      throw InputError("predicted cloud", "spans " + std::to_string(2.0 * f.half_major) + " x " +
                                              std::to_string(2.0 * f.half_minor) + " x " + std::to_string(height) +
                                              " m: tiling it by the camera's footprint would take more than " +
                                              std::to_string(static_cast<int>(kMaxTiledViews)) + " views");
    const int rings = std::max(1, static_cast<int>(std::ceil(height / up)));
    const int n = std::max(perRing(rings), static_cast<int>(std::ceil(perimeter / across)));
    std::vector<CandidateView> views;
    for (int i = 0; i < rings; ++i) {
      const double z = f.zmin + height * (i + 0.5) / rings;
      const auto r = ring(Band{s, across, n, teamShare(rings), z, 0.5 * height / rings});  // each view covers its band
      views.insert(views.end(), r.begin(), r.end());
    }
    // Straight down from s above the top, tiled over the footprint (the image's height runs
    // along the yaw, here the footprint's major axis).
    const int along = std::max(1, static_cast<int>(std::ceil(2.0 * f.half_major / up)));
    const int wide = std::max(1, static_cast<int>(std::ceil(2.0 * f.half_minor / across)));
    for (int i = 0; i < along; ++i)
      for (int j = 0; j < wide; ++j) {
        const Eigen::Vector2d xy = f.footprint_centre + f.axis_major * f.half_major * ((2.0 * i + 1.0) / along - 1.0) +
                                   f.axis_minor * f.half_minor * ((2.0 * j + 1.0) / wide - 1.0);
        CandidateView v;
        v.position = Eigen::Vector3d(xy.x(), xy.y(), f.zmax + s);
        v.yaw = std::atan2(f.axis_major.y(), f.axis_major.x());
        v.pitch = M_PI / 2;
        views.push_back(v);
      }
    return views;
  }
};

// As `standoff`, but each band's views stand on its contour at distance s (horizontally) from
// the band's nearest predicted point, not on an ellipse s outside the whole footprint's
// extents: a fuselage between wings and tail, or a hull under rigging 30 m wider, is then seen
// from s, where the ellipse can put it beyond a short camera's range
// (results/benchmark_hard/ANALYSIS.md: view-space ceilings). Each view faces its nearest point.
class StandoffContourViewSpace : public StandoffViewSpace {
 public:
  using StandoffViewSpace::StandoffViewSpace;
  // Distance-grid cells of one band (a 300 m ship at the finest cell: ~600k).
  static constexpr double kMaxContourCells = 4.0e6;
  std::vector<CandidateView> generate(const ObjectFrame& f) const override {
    return tiled(f, [&](const Band& b) {
      auto views = contourRing(f, b.standoff, b.across, b.min_views, b.z, b.half_band);
      return views.empty() ? ellipseRing(f, b.standoff, b.ellipse_views, b.z, b.z) : views;  // a band without points
    });
  }

 private:
  std::vector<CandidateView> contourRing(const ObjectFrame& f, double s, double across, int min_n, double z,
                                         double half_band) const {
    if (!(s > 1e-6)) return {};  // all points in one place (d_max 0): no contour, the ellipse's views
    std::vector<Eigen::Vector2d> pts;
    for (const auto& p : *f.points)
      if (std::abs(p.z() - z) <= half_band) pts.push_back(p.head<2>().cast<double>());
    if (pts.empty()) return {};
    // A grid of cell s / 4, finer while the contour holds too few cells for min_n views.
    std::vector<CandidateView> views;
    for (double cell = s / 4.0; views.size() < static_cast<std::size_t>(min_n) && cell >= s / 32.0; cell *= 0.5)
      views = contourRing(pts, s, across, min_n, z, cell, f.footprint_centre);
    return views;
  }
  std::vector<CandidateView> contourRing(const std::vector<Eigen::Vector2d>& pts, double s, double across, int min_n,
                                         double z, double cell, const Eigen::Vector2d& centre) const {
    // Distance to the nearest band point on the grid, points bucketed by cell.
    Eigen::Vector2d lo = pts[0], hi = pts[0];
    for (const auto& q : pts) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    lo.array() -= s + 2.0 * cell;
    hi.array() += s + 2.0 * cell;
    const double cells = std::ceil((hi.x() - lo.x()) / cell) * std::ceil((hi.y() - lo.y()) / cell);
    if (!(cells <= kMaxContourCells)) return {};  // the ellipse's views instead
    const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)), ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / cell));
    std::vector<std::vector<int>> bucket(static_cast<std::size_t>(nx) * ny);
    auto cellOf = [&](const Eigen::Vector2d& q) {
      return std::make_pair(std::clamp(static_cast<int>((q.x() - lo.x()) / cell), 0, nx - 1),
                            std::clamp(static_cast<int>((q.y() - lo.y()) / cell), 0, ny - 1));
    };
    for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
      const auto [cx, cy] = cellOf(pts[i]);
      bucket[static_cast<std::size_t>(cy) * nx + cx].push_back(i);
    }
    const int reach = static_cast<int>(std::ceil((s + cell) / cell));
    struct Spot {
      Eigen::Vector2d xy;
      int nearest;
      double angle;
    };
    std::vector<Spot> contour;
    for (int cy = 0; cy < ny; ++cy)
      for (int cx = 0; cx < nx; ++cx) {
        const Eigen::Vector2d c(lo.x() + (cx + 0.5) * cell, lo.y() + (cy + 0.5) * cell);
        double best = std::numeric_limits<double>::infinity();
        int nearest = -1;
        for (int y = std::max(0, cy - reach); y <= std::min(ny - 1, cy + reach); ++y)
          for (int x = std::max(0, cx - reach); x <= std::min(nx - 1, cx + reach); ++x)
            for (int i : bucket[static_cast<std::size_t>(y) * nx + x]) {
              const double d = (pts[i] - c).norm();
              if (d < best) best = d, nearest = i;
            }
        if (nearest >= 0 && std::abs(best - s) <= 0.5 * cell) {
          const Eigen::Vector2d r = c - centre;
          contour.push_back({c, nearest, std::atan2(r.y(), r.x())});
        }
      }
    if (contour.empty()) return {};
    // Spots `spacing` apart, walking round the footprint's centre (deterministic); a large
    // team gets them closer.
    std::sort(contour.begin(), contour.end(), [](const Spot& a, const Spot& b) { return a.angle < b.angle; });
    std::vector<const Spot*> taken;
    for (double spacing = across; spacing >= 0.5 * cell; spacing *= 0.8) {
      taken.clear();
      for (const auto& spot : contour)
        if (std::none_of(taken.begin(), taken.end(), [&](const Spot* t) { return (t->xy - spot.xy).norm() < spacing; }))
          taken.push_back(&spot);
      if (static_cast<int>(taken.size()) >= min_n) break;
    }
    std::vector<CandidateView> views;
    for (const Spot* spot : taken) {
      CandidateView v;
      v.position = Eigen::Vector3d(spot->xy.x(), spot->xy.y(), z);
      const Eigen::Vector2d dir = pts[spot->nearest] - spot->xy;
      v.yaw = std::atan2(dir.y(), dir.x());
      views.push_back(v);
    }
    return views;
  }
};

// pitched_cap while its rings stand within the camera's reach of the footprint's sides,
// standoff_contour where they would not: round a 150 m hull the rings (centred, circular) stand
// 60-80 m off its sides, beyond a 25 m camera, and the team sees nothing from them
// (results/benchmark_hard/ANALYSIS.md). The test is on the object frame alone, so every robot
// and every round decides it afresh from its own prediction.
class PitchedCapOrContourViewSpace : public ViewSpace {
 public:
  explicit PitchedCapOrContourViewSpace(const CandidateViewConfig& c) : ViewSpace(c), near_(c), far_(c) {}
  std::vector<CandidateView> generate(const ObjectFrame& f) const override {
    return contour(f) ? far_.generate(f) : near_.generate(f);
  }
  std::string placedBy(const ObjectFrame& f) const override { return contour(f) ? "standoff_contour" : c_.type; }

 private:
  // A cloud too large to tile (stray or hostile) keeps the rings, as pitched_cap would.
  bool contour(const ObjectFrame& f) const {
    return ringsOutOfReach(f) && far_.tilingViews(f) <= StandoffViewSpace::kMaxTiledViews;
  }
  // The innermost ring's distance from the footprint's sides (its minor half-extent): what the
  // nearest ring views have to see across.
  bool ringsOutOfReach(const ObjectFrame& f) const {
    double innermost = std::numeric_limits<double>::infinity();
    for (const auto& ring : c_.rings) innermost = std::min(innermost, withinReach(ring.radius_of_d_max * f.d_max, f.r_horizontal));
    return std::isfinite(innermost - f.half_minor) && innermost - f.half_minor > c_.contour_beyond_range * c_.camera_max_range;
  }
  PitchedCapViewSpace near_;
  StandoffContourViewSpace far_;
};

}  // namespace

MAPNBV_REGISTER(ViewSpace, PaperViewSpace, "paper");
MAPNBV_REGISTER(ViewSpace, PitchedViewSpace, "pitched");
MAPNBV_REGISTER(ViewSpace, PitchedCapViewSpace, "pitched_cap");
MAPNBV_REGISTER(ViewSpace, EllipseCapViewSpace, "ellipse_cap");
MAPNBV_REGISTER(ViewSpace, StandoffViewSpace, "standoff");
MAPNBV_REGISTER(ViewSpace, StandoffContourViewSpace, "standoff_contour");
MAPNBV_REGISTER(ViewSpace, PitchedCapOrContourViewSpace, "pitched_cap_or_contour");

std::vector<std::string> viewSpaceTypes() { return Registry<ViewSpace>::types(); }

std::vector<CandidateView> generateCandidateViews(const PointCloud& predicted, const CandidateViewConfig& config,
                                                  const SceneOccupancy* obstacles, std::string* placed_by) {
  if (predicted.empty()) throw InputError("predicted cloud", "is empty: no candidate views can be placed");
  const ObjectFrame frame = objectFrame(predicted, config.extent_percentile);
  const auto space = Registry<ViewSpace>::create(config.type, config, "candidates.type");
  if (placed_by) *placed_by = space->placedBy(frame);
  std::vector<CandidateView> all = space->generate(frame), kept;
  kept.reserve(all.size());
  const double safety2 = config.safety_distance * config.safety_distance;
  for (const auto& v : all) {
    if (v.position.z() < config.ground_height + config.min_height) continue;  // below the ground
    bool too_close = false;
    for (size_t i = 0; config.safety_distance > 0.0 && i < predicted.size() && !too_close; ++i)
      too_close = (predicted[i].cast<double>() - v.position).squaredNorm() < safety2;
    if (too_close) continue;
    if (obstacles && obstacles->occupiedWithin(v.position, config.obstacle_clearance)) continue;  // inside an obstacle
    kept.push_back(v);
  }
  return kept;
}

}  // namespace mapnbv
