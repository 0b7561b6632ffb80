#pragma once
// Pinhole depth camera, optical frame (z forward, x right, y down).
#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"

namespace mapnbv {

struct CameraConfig {
  int width = 640;
  int height = 480;
  double hfov_deg = 90.0;
  double min_range = 0.1;   // metres
  double max_range = 100.0; // metres
  double noise_stddev = 0.0; // metres, Gaussian on depth (simulator only)

  static CameraConfig fromConfig(ConfigReader& reader);  // validates, names bad keys
};

class CameraModel {
 public:
  CameraModel() = default;
  CameraModel(int width, int height, double fx, double fy, double cx, double cy,
              double min_range = 0.1, double max_range = 100.0);
  static CameraModel fromHorizontalFov(int width, int height, double hfov_rad,
                                       double min_range = 0.1, double max_range = 100.0);
  static CameraModel fromConfig(const CameraConfig& config);

  int width() const { return width_; }
  int height() const { return height_; }
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  double cx() const { return cx_; }
  double cy() const { return cy_; }
  double minRange() const { return min_range_; }
  double maxRange() const { return max_range_; }
  double horizontalFov() const;
  double verticalFov() const;

  // Ray through pixel centre (u + 0.5, v + 0.5), with z = 1 (so depth * ray = point).
  Eigen::Vector3f pixelRay(int u, int v) const;
  // Point in the optical frame from a pixel and its depth (z).
  Eigen::Vector3f backProject(double u, double v, double depth) const;
  // Project an optical-frame point to continuous pixel coordinates; false if behind the camera.
  bool project(const Eigen::Vector3f& p, double* u, double* v) const;
  // True if the point projects inside the image and lies within [min_range, max_range] in z.
  bool inView(const Eigen::Vector3f& p) const;

 private:
  int width_ = 640, height_ = 480;
  double fx_ = 320, fy_ = 320, cx_ = 320, cy_ = 240;
  double min_range_ = 0.1, max_range_ = 100.0;
};

}  // namespace mapnbv
