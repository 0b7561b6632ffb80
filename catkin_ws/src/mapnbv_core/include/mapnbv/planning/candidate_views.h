#pragma once
// Candidate views around the predicted cloud, from a view space chosen by `type:`:
//   paper        the paper's (Section IV, "generateCandidatePoses"): one circle at the centre's
//                height with radius 1.5 * d_max, two at +/- 0.25 * z-range with radius
//                1.2 * d_max (d_max = largest distance of a predicted point from the centre),
//                views every 30 degrees, yaw facing the centre, no roll or pitch
//   pitched      the same rings, each view pitched to look at the predicted centre
//   pitched_cap  pitched rings plus a cap: a ring above the object's top looking down at the
//                centre, and one view straight above
//   ellipse_cap  shape-following rings: ellipses around the predicted footprint (its principal
//                axes) grown by a stand-off, views facing the footprint's inward normal and
//                pitched to the centre, so elongated objects are seen from a similar distance
//                along their length; plus the cap
//   standoff     views tiled by the camera's footprint, for objects of any size: shape-following
//                ellipses at a stand-off within the camera's range, stacked in height until their
//                image bands cover the object's height, as many views per ring as the footprint
//                needs, and straight-down views tiled over the top; a 250 m tower or a 300 m ship
//                is then seen from within range, where the paper's rings (1.2-1.5 d_max out) see
//                nothing of it
//   standoff_contour  as standoff, but each band's views stand at the stand-off from the band's
//                nearest predicted point (its contour at that distance), not on an ellipse
//                around the whole footprint's extents: a fuselage between wings and tail, or a
//                hull under wide rigging, is seen from the stand-off; each view faces its
//                nearest point
//   pitched_cap_or_contour  pitched_cap, unless its innermost ring would stand farther than
//                contour_beyond_range x the camera's range from the footprint's sides (a long
//                hull or train seen by a short camera): then standoff_contour
// Views below the ground (ground_height + min_height) or closer than safety_distance to a
// predicted point are discarded (both off in the paper's setup), and so are views inside an
// obstacle: within obstacle_clearance of an occupied cell of the scene OctoMap, when one is given
// (clearance 0: the view's own cell is occupied).
#include <cmath>
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/sensing/camera_model.h"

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
  std::string type = "paper";  // paper | pitched | pitched_cap | ellipse_cap | standoff | standoff_contour |
                               // pitched_cap_or_contour
  std::vector<CandidateRing> rings = {{0.0, 1.5}, {0.25, 1.2}, {-0.25, 1.2}};
  double step_deg = 30.0;
  // Cap (pitched_cap, ellipse_cap): a ring cap_height_of_d_max * d_max above the object's top
  // with radius cap_radius_of_d_max * d_max, views every cap_step_deg, plus one straight above.
  double cap_height_of_d_max = 0.6;
  double cap_radius_of_d_max = 0.6;
  double cap_step_deg = 60.0;
  // Rings and cap within the camera's reach (the rings of paper, pitched and pitched_cap, the cap
  // of pitched_cap and ellipse_cap): a ring's radius at most the footprint's horizontal radius
  // (from the centre) + within_range_of_range x the camera's max range, the cap at most that far
  // above the top. The paper's rings at 1.2-1.5 d_max assume a camera that reaches any distance;
  // around a 40 m tower whose prediction goes on upward (d_max 25 m) a 25 m camera on them sees
  // nothing. 0: no bound (the paper).
  double within_range_of_range = 0.0;
  // pitched_cap_or_contour: the contour once the innermost ring's radius less the footprint's
  // minor half-extent exceeds this x the camera's max range (1: its nearest views would see
  // nothing of the object's sides).
  double contour_beyond_range = 1.0;
  // Ellipse rings (ellipse_cap): footprint half-extents plus standoff_of_d_max * d_max; ring
  // heights from `rings` (their radius factors are not used).
  double standoff_of_d_max = 0.6;
  // Stand-off tiling (standoff): the stand-off is standoff_of_d_max * d_max, at most
  // standoff_of_range * the camera's max range; neighbouring views share `overlap` of their
  // image footprint at that distance.
  double standoff_of_range = 0.5;
  double overlap = 0.3;
  double max_pitch_deg = 80.0;       // pitched views: |pitch| at most this (cap: the top view is 90)
  double safety_distance = 0.0;      // metres to the nearest predicted point; 0: no check
  double min_height = -1e9;          // metres above ground_height; default: no ground check
  double ground_height = 0.0;
  double obstacle_clearance = 0.0;   // metres to the nearest occupied OctoMap cell
  // Centre, d_max, z range and footprint from this quantile of the predicted points (1 - it for
  // minima) rather than their extremes, so that stray predicted points do not throw the views
  // far out; 1: the paper's maximum.
  double extent_percentile = 1.0;
  // View spaces that follow the team: at least min_views_per_robot x team_size views on the
  // rings (the azimuth step is refined when the rings hold fewer), so that a large team still
  // has views to spread over. team_size is no YAML key: the planner sets it (the roster's size
  // in ROS, the team in the batch runner); 1 leaves the configured step alone for teams of up
  // to 12 on the default 3 rings of 12.
  int min_views_per_robot = 3;
  int team_size = 1;
  // The camera the views are for (no YAML keys: forCamera sets them from the planner's camera).
  double camera_hfov = M_PI / 2;
  double camera_vfov = 2.0 * std::atan(0.75);
  double camera_max_range = 80.0;

  static CandidateViewConfig fromConfig(ConfigReader& reader);
  void forCamera(const CameraConfig& camera);
};

// Names of the registered view spaces.
std::vector<std::string> viewSpaceTypes();

// Views on the configured rings around `predicted` (throws InputError on an empty cloud);
// `obstacles` (optional) is the scene OctoMap whose occupied cells views must keep clear of.
// `placed_by` (optional) gets the view space that placed them: config.type, unless it handed
// over to another (pitched_cap_or_contour: standoff_contour where the rings are out of reach).
std::vector<CandidateView> generateCandidateViews(const PointCloud& predicted, const CandidateViewConfig& config,
                                                  const SceneOccupancy* obstacles = nullptr,
                                                  std::string* placed_by = nullptr);

}  // namespace mapnbv
