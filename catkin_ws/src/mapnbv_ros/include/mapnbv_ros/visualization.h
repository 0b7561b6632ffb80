#pragma once
// rviz markers of the MAP-NBV nodes and the colours they use, built from the core's types so the
// nodes only publish them:
//  - planMarkers: a planner round (candidate views as arrows coloured by information gain,
//    infeasible ones grey, unplanned ones thin; the chosen view as a bold arrow and the planned
//    path as a line strip in the robot's colour);
//  - linkMarkers: communication links of the relay (LINE_LIST per subgraph, a label each);
//  - occupiedCells: OctoMap occupied cells as points, for a PointCloud2 that rviz draws as boxes
//    (octomap_rviz_plugins is not packaged in Debian; rviz 1.14 with Mesa corrupts its heap on
//    large CUBE_LIST markers, so no marker here).
// Each MarkerArray starts with a DELETEALL, so markers of an earlier message never linger.
// Colours agree with mapnbv_viz (Okabe-Ito robot palette, viridis for gain) and with the rviz
// configurations of scripts/make_rviz_config.py (same robot palette).
#include <geometry_msgs/Quaternion.h>
#include <ros/time.h>
#include <std_msgs/ColorRGBA.h>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "mapnbv/common/types.h"
#include "mapnbv/planning/nbv_planner.h"

namespace octomap {
class OcTree;
}

namespace mapnbv_ros {
namespace viz {

// Robot palette: Okabe & Ito's colour-blind-safe colours (black left out), repeating after
// robotPaletteSize() robots; negative ids are dark grey.
std_msgs::ColorRGBA robotColour(int robot_id, float alpha = 1.0f);
int robotPaletteSize();
// Viridis colour map of t in [0, 1] (clamped; non-finite t is 0): dark purple = low, yellow = high.
std_msgs::ColorRGBA colourMap(double t, float alpha = 1.0f);
// Colour of a candidate view's gain: colourMap(gain / max_gain), the low end when max_gain <= 0.
std_msgs::ColorRGBA gainColour(double gain, double max_gain, float alpha = 1.0f);
// Candidates whose path planning failed (unreachable): grey.
std_msgs::ColorRGBA infeasibleColour(float alpha = 1.0f);

// Orientation whose +x axis (an rviz arrow's direction) looks along a view with `yaw` about the
// world z axis and `pitch` about the body y axis (> 0 looks down), as mapnbv::poseFromXYZYaw.
geometry_msgs::Quaternion viewOrientation(double yaw, double pitch);

struct PlanMarkerOptions {
  std::string frame = "world";
  int robot_id = 0;
  int round = 0;
  double arrow_length = 2.0;  // m; widths and the label scale with it
  double camera_pitch = 0.0;  // rad, camera mount: added to each view's pitch (where it looks)
};

// Markers of one planning decision (namespaces and ids are fixed):
//   "candidates" id k: ARROW of candidate k (thin when its path was not planned, grey when
//                      planned and unreachable, else coloured by gain / the round's largest gain);
//   "gains" id k: TEXT_VIEW_FACING, candidate k's gain as a number (same colour);
//   "chosen" id 0: bold ARROW in the robot's colour (only when a view was chosen);
//   "path" id 0: LINE_STRIP start -> waypoints -> view in the robot's colour (when chosen);
//   "label" id 0: TEXT_VIEW_FACING "robot i round t: gain G" above the chosen view.
// `start` is the robot's position when it decided.
visualization_msgs::MarkerArray planMarkers(const mapnbv::NbvDecision& decision, const Eigen::Vector3d& start,
                                            const PlanMarkerOptions& options, const ros::Time& stamp);

// Communication links as the relay sees them: robots with a known position, grouped by
// mapnbv::communicationSubgraphs(positions, range) (range <= 0: unlimited). Per subgraph s:
// "links" id s: LINE_LIST of the direct links (pairs within range) in the colour of the
// subgraph's lowest-ID robot (omitted for a robot alone); "subgraphs" id s: TEXT_VIEW_FACING
// "subgraph {0, 1}" above its members' centroid. `scale` is the text height (m).
visualization_msgs::MarkerArray linkMarkers(const std::vector<Eigen::Vector3d>& positions, const std::vector<bool>& known,
                                            double range, const std::string& frame, const ros::Time& stamp,
                                            double scale = 1.0);

// Centres of the occupied cells of `tree` at its finest resolution (a pruned, coarser occupied
// leaf is expanded into its cells). At most `max_cells` cells (0 = all); `truncated` (optional)
// tells whether some were left out.
mapnbv::PointCloud occupiedCells(const octomap::OcTree& tree, std::size_t max_cells = 0, bool* truncated = nullptr);

}  // namespace viz
}  // namespace mapnbv_ros
