#include "mapnbv/sensing/camera_model.h"

#include <cmath>

namespace mapnbv {

CameraConfig CameraConfig::fromConfig(ConfigReader& r) {
  CameraConfig c;
  r.get("width", &c.width);
  r.get("height", &c.height);
  r.get("hfov_deg", &c.hfov_deg);
  r.get("min_range", &c.min_range);
  r.get("max_range", &c.max_range);
  r.get("noise_stddev", &c.noise_stddev);
  r.rejectUnknownKeys();
  r.checkRange("width", c.width, 1, 16384);
  r.checkRange("height", c.height, 1, 16384);
  if (!(c.hfov_deg > 0.0 && c.hfov_deg < 180.0))
    r.fail("hfov_deg", "expected a horizontal field of view in (0, 180) degrees, got " + std::to_string(c.hfov_deg));
  r.checkNonNegative("min_range", c.min_range);
  if (!(c.max_range > c.min_range)) r.fail("max_range", "expected max_range > min_range");
  r.checkNonNegative("noise_stddev", c.noise_stddev);
  return c;
}

CameraModel::CameraModel(int width, int height, double fx, double fy, double cx, double cy, double min_range,
                         double max_range)
    : width_(width), height_(height), fx_(fx), fy_(fy), cx_(cx), cy_(cy), min_range_(min_range),
      max_range_(max_range) {}

CameraModel CameraModel::fromHorizontalFov(int width, int height, double hfov_rad, double min_range,
                                           double max_range) {
  const double f = 0.5 * width / std::tan(0.5 * hfov_rad);  // square pixels
  return CameraModel(width, height, f, f, 0.5 * width, 0.5 * height, min_range, max_range);
}

CameraModel CameraModel::fromConfig(const CameraConfig& c) {
  return fromHorizontalFov(c.width, c.height, c.hfov_deg * M_PI / 180.0, c.min_range, c.max_range);
}

double CameraModel::horizontalFov() const { return 2.0 * std::atan(0.5 * width_ / fx_); }
double CameraModel::verticalFov() const { return 2.0 * std::atan(0.5 * height_ / fy_); }

Eigen::Vector3f CameraModel::pixelRay(int u, int v) const {
  return Eigen::Vector3f(static_cast<float>((u + 0.5 - cx_) / fx_), static_cast<float>((v + 0.5 - cy_) / fy_), 1.f);
}

Eigen::Vector3f CameraModel::backProject(double u, double v, double depth) const {
  return Eigen::Vector3f(static_cast<float>((u - cx_) / fx_ * depth), static_cast<float>((v - cy_) / fy_ * depth),
                         static_cast<float>(depth));
}

bool CameraModel::project(const Eigen::Vector3f& p, double* u, double* v) const {
  if (!(p.z() > 0.f)) return false;
  *u = fx_ * p.x() / p.z() + cx_;
  *v = fy_ * p.y() / p.z() + cy_;
  return true;
}

bool CameraModel::inView(const Eigen::Vector3f& p) const {
  double u, v;
  if (!project(p, &u, &v)) return false;
  return u >= 0 && u < width_ && v >= 0 && v < height_ && p.z() >= min_range_ && p.z() <= max_range_;
}

}  // namespace mapnbv
