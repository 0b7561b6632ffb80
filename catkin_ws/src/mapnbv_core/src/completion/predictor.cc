#include "mapnbv/completion/predictor.h"

#include <cmath>
#include <limits>

#include "mapnbv/common/registry.h"
#include "mapnbv/completion/point_sampling.h"
#include "mapnbv/metrics/reconstruction_metrics.h"

namespace mapnbv {

PredictorConfig PredictorConfig::fromConfig(ConfigReader& r) {
  PredictorConfig c;
  r.get("type", &c.type);
  r.get("model_path", &c.model_path);
  c.model_path = r.resolvePath(c.model_path);
  r.get("threads", &c.threads);
  r.get("input_points", &c.input_points);
  if (r.has("filter")) {
    ConfigReader f = r.child("filter");
    c.filter = PredictionFilterConfig::fromConfig(f);
    f.rejectUnknownKeys();
  }
  r.checkRange("input_points", c.input_points, 1, 1000000);
  r.checkOneOf("type", c.type, Registry<Predictor>::types());
  r.checkRange("threads", c.threads, 1, 256);
  return c;
}

PointCloud Predictor::predict(const PointCloud& observed, FilterStats* stats) const {
  if (observed.empty()) throw InputError("observed cloud", "is empty: nothing to predict from");
  const RawPrediction raw = predictRaw(observed);
  if (!config_.filter.enabled) return raw.points;
  return filterPrediction(observed, raw.points, raw.errors.empty() ? nullptr : &raw.errors, config_.filter, stats);
}

namespace {

// "Prediction = observation": what the baselines without prediction use.
class IdentityPredictor : public Predictor {
 public:
  using Predictor::Predictor;
  RawPrediction predictRaw(const PointCloud& observed) const override { return {observed, {}}; }
};
MAPNBV_REGISTER(Predictor, IdentityPredictor, "none");

// Footprint frame of a cloud: the rotation about z whose axis-aligned box of the footprint has
// the least area (robust for one-sided views, where principal components tilt towards the seen
// parts), and the centre of the footprint's extent along those axes (not the mean: one-sided
// views bias it).
struct Footprint {
  Eigen::Matrix2d axes;  // columns: footprint directions
  Eigen::Vector2d centre;  // in footprint coordinates
};

Footprint footprintOf(const PointCloud& observed) {
  double best_area = std::numeric_limits<double>::infinity(), best_angle = 0.0;
  for (int step = 0; step < 180; ++step) {
    const double a = step * (M_PI / 2) / 180;
    const double ca = std::cos(a), sa = std::sin(a);
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : observed) {
      const double u = ca * p.x() + sa * p.y(), v = -sa * p.x() + ca * p.y();
      x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
    }
    const double area = (x1 - x0) * (y1 - y0);
    if (area < best_area - 1e-12) best_area = area, best_angle = a;
  }
  Footprint f;
  f.axes << std::cos(best_angle), -std::sin(best_angle), std::sin(best_angle), std::cos(best_angle);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (const auto& p : observed) {
    const Eigen::Vector2d q = f.axes.transpose() * p.head<2>().cast<double>();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  f.centre = 0.5 * (lo + hi);
  return f;
}

// A shape prior without learning: the observed cloud plus its reflections about the two
// vertical planes through the centre of its footprint along the footprint's axes (and their
// composition, a half turn). Airplanes, ships, trains, rockets and towers are close to such
// symmetries, so the unseen far side and far end get predicted points the planner can go and
// look at.
class PrincipalSymmetryPredictor : public Predictor {
 public:
  using Predictor::Predictor;
  RawPrediction predictRaw(const PointCloud& observed) const override {
    const Footprint f = footprintOf(observed);
    PointCloud out = observed;
    out.reserve(observed.size() * 4);
    for (int flips = 1; flips < 4; ++flips) {
      for (const auto& p : observed) {
        Eigen::Vector2d q = f.axes.transpose() * p.head<2>().cast<double>();
        if (flips & 1) q.x() = 2 * f.centre.x() - q.x();
        if (flips & 2) q.y() = 2 * f.centre.y() - q.y();
        const Eigen::Vector2d w = f.axes * q;
        out.emplace_back(static_cast<float>(w.x()), static_cast<float>(w.y()), p.z());
      }
    }
    return {out, {}};
  }
};
MAPNBV_REGISTER(Predictor, PrincipalSymmetryPredictor, "principal_symmetry");

// Bilateral symmetry: the observation plus its reflection about the vertical plane that maps it
// best onto itself (least mean squared distance of the reflected points to the observation, on a
// 1024-point subset). Plane normals are searched in 1-degree steps; each plane passes through the
// middle of the observation's extent along its normal (rotation-invariant, unlike a box centre).
class MirrorPredictor : public Predictor {
 public:
  using Predictor::Predictor;
  RawPrediction predictRaw(const PointCloud& observed) const override {
    const PointCloud probe = farthestPointSample(observed, std::min<int>(1024, static_cast<int>(observed.size())), 0);
    const NearestNeighbors nn(probe);
    auto plane = [&](int deg) {
      const Eigen::Vector2f n(static_cast<float>(std::cos(deg * M_PI / 180)), static_cast<float>(std::sin(deg * M_PI / 180)));
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      for (const auto& p : observed) {
        const float t = p.head<2>().dot(n);
        lo = std::min(lo, t), hi = std::max(hi, t);
      }
      return std::make_pair(n, 0.5f * (lo + hi));
    };
    auto reflect = [](const Point& p, const Eigen::Vector2f& n, float offset) {
      const Eigen::Vector2f r = p.head<2>() - 2.f * (p.head<2>().dot(n) - offset) * n;
      return Point(r.x(), r.y(), p.z());
    };
    double best = std::numeric_limits<double>::infinity();
    int best_deg = 0;
    for (int deg = 0; deg < 180; ++deg) {
      const auto [n, offset] = plane(deg);
      double cost = 0.0;
      for (const auto& p : probe) cost += nn.squaredDistance(reflect(p, n, offset));
      if (cost < best - 1e-12) best = cost, best_deg = deg;
    }
    const auto [n, offset] = plane(best_deg);
    PointCloud out = observed;
    out.reserve(2 * observed.size());
    for (const auto& p : observed) out.push_back(reflect(p, n, offset));
    return {out, {}};
  }
};
MAPNBV_REGISTER(Predictor, MirrorPredictor, "mirror");

}  // namespace

std::unique_ptr<Predictor> Predictor::create(const PredictorConfig& config) {
  return Registry<Predictor>::create(config.type, config, "predictor.type");
}

}  // namespace mapnbv
