#include "mapnbv/planning/candidate_views.h"

#include <cmath>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"

namespace mapnbv {

Transform CandidateView::pose() const { return poseFromXYZYaw(position, yaw, pitch); }

CandidateViewConfig CandidateViewConfig::fromConfig(ConfigReader& r) {
  CandidateViewConfig c;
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
  if (!(c.step_deg > 0.0 && c.step_deg <= 360.0)) r.fail("step_deg", "expected a step in (0, 360] degrees");
  return c;
}

std::vector<CandidateView> generateCandidateViews(const PointCloud& predicted, const CandidateViewConfig& config) {
  if (predicted.empty()) throw InputError("predicted cloud", "is empty: no candidate views can be placed");
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double zmin = 1e300, zmax = -1e300;
  for (const auto& p : predicted) {
    centre += p.cast<double>();
    zmin = std::min(zmin, static_cast<double>(p.z()));
    zmax = std::max(zmax, static_cast<double>(p.z()));
  }
  centre /= static_cast<double>(predicted.size());
  double d_max = 0.0;
  for (const auto& p : predicted) d_max = std::max(d_max, (p.cast<double>() - centre).norm());
  const double z_range = zmax - zmin;
  const int steps = std::max(1, static_cast<int>(std::lround(360.0 / config.step_deg)));
  std::vector<CandidateView> views;
  views.reserve(config.rings.size() * steps);
  for (const auto& ring : config.rings) {
    const double radius = ring.radius_of_d_max * d_max;
    const double z = centre.z() + ring.height_offset_of_z_range * z_range;
    for (int k = 0; k < steps; ++k) {
      const double az = 2.0 * M_PI * k / steps;
      CandidateView v;
      v.position = Eigen::Vector3d(centre.x() + radius * std::cos(az), centre.y() + radius * std::sin(az), z);
      v.yaw = yawFacing(v.position, centre);
      views.push_back(v);
    }
  }
  return views;
}

}  // namespace mapnbv
