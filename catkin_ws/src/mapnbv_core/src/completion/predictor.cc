#include "mapnbv/completion/predictor.h"

#include <cmath>
#include <limits>

#include "mapnbv/common/registry.h"

namespace mapnbv {

PredictorConfig PredictorConfig::fromConfig(ConfigReader& r) {
  PredictorConfig c;
  r.get("type", &c.type);
  r.get("model_path", &c.model_path);
  c.model_path = r.resolvePath(c.model_path);
  r.get("threads", &c.threads);
  r.get("input_points", &c.input_points);
  r.checkRange("input_points", c.input_points, 1, 1000000);
  r.checkOneOf("type", c.type, Registry<Predictor>::types());
  r.checkRange("threads", c.threads, 1, 256);
  return c;
}

namespace {

// "Prediction = observation": what the baselines without prediction use.
class IdentityPredictor : public Predictor {
 public:
  explicit IdentityPredictor(const PredictorConfig&) {}
  PointCloud predict(const PointCloud& observed) const override {
    if (observed.empty()) throw InputError("observed cloud", "is empty: nothing to predict from");
    return observed;
  }
};
MAPNBV_REGISTER(Predictor, IdentityPredictor, "none");

// A shape prior without learning: the observed cloud plus its reflections about the two
// vertical planes through the centre of its footprint along the footprint's axes
// (and their composition, a half turn). Airplanes, ships, trains, rockets and towers are close
// to such symmetries, so the unseen far side and far end get predicted points the planner can
// go and look at. Stand-in until the completion network is configured.
class PrincipalSymmetryPredictor : public Predictor {
 public:
  explicit PrincipalSymmetryPredictor(const PredictorConfig&) {}
  PointCloud predict(const PointCloud& observed) const override {
    if (observed.empty()) throw InputError("observed cloud", "is empty: nothing to predict from");
    // Footprint axes: the rotation whose axis-aligned box of the footprint has the least area
    // (robust for one-sided views, where principal components tilt towards the seen parts).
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
    Eigen::Matrix2d axes;  // columns: footprint directions
    axes << std::cos(best_angle), -std::sin(best_angle), std::sin(best_angle), std::cos(best_angle);
    // Centre of the footprint's extent along each axis (not the mean: one-sided views bias it).
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (const auto& p : observed) {
      const Eigen::Vector2d q = axes.transpose() * p.head<2>().cast<double>();
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const Eigen::Vector2d c = 0.5 * (lo + hi);
    PointCloud out = observed;
    out.reserve(observed.size() * 4);
    for (int flips = 1; flips < 4; ++flips) {
      for (const auto& p : observed) {
        Eigen::Vector2d q = axes.transpose() * p.head<2>().cast<double>();
        if (flips & 1) q.x() = 2 * c.x() - q.x();
        if (flips & 2) q.y() = 2 * c.y() - q.y();
        const Eigen::Vector2d w = axes * q;
        out.emplace_back(static_cast<float>(w.x()), static_cast<float>(w.y()), p.z());
      }
    }
    return out;
  }
};
MAPNBV_REGISTER(Predictor, PrincipalSymmetryPredictor, "principal_symmetry");

}  // namespace

std::unique_ptr<Predictor> Predictor::create(const PredictorConfig& config) {
  return Registry<Predictor>::create(config.type, config, "predictor.type");
}

}  // namespace mapnbv
