#pragma once
// Candidate views (paper Section IV, "generateCandidatePoses"): circles around the centre of the
// predicted cloud. One circle at the centre's height with radius 1.5 * d_max, two at
// +/- 0.25 * z-range with radius 1.2 * d_max (d_max = largest distance of a predicted point from
// the centre), views every 30 degrees, yaw facing the centre, no roll or pitch.
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"

namespace mapnbv {

struct CandidateView {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;    // rad, facing the centre
  double pitch = 0.0;  // rad, > 0 looks down (0 in the paper's view space)
  Transform pose() const;  // base_link in world
};

struct CandidateRing {
  double height_offset_of_z_range = 0.0;  // ring height = centre.z + offset * z-range
  double radius_of_d_max = 1.5;           // ring radius = factor * d_max
};

struct CandidateViewConfig {
  std::vector<CandidateRing> rings = {{0.0, 1.5}, {0.25, 1.2}, {-0.25, 1.2}};
  double step_deg = 30.0;

  static CandidateViewConfig fromConfig(ConfigReader& reader);
};

// Views on the configured rings around `predicted` (throws InputError on an empty cloud).
std::vector<CandidateView> generateCandidateViews(const PointCloud& predicted, const CandidateViewConfig& config);

}  // namespace mapnbv
