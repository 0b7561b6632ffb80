#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "mapnbv/common/transforms.h"
#include "mapnbv_ros/visualization.h"

using namespace mapnbv_ros;
using visualization_msgs::Marker;

namespace {

bool sameColour(const std_msgs::ColorRGBA& a, const std_msgs::ColorRGBA& b) {
  return std::abs(a.r - b.r) < 1e-4 && std::abs(a.g - b.g) < 1e-4 && std::abs(a.b - b.b) < 1e-4 &&
         std::abs(a.a - b.a) < 1e-4;
}

// Direction of a marker's +x axis (an arrow's direction).
Eigen::Vector3d arrowDirection(const geometry_msgs::Quaternion& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z) * Eigen::Vector3d::UnitX();
}

std::map<std::string, std::vector<Marker>> byNamespace(const visualization_msgs::MarkerArray& a) {
  std::map<std::string, std::vector<Marker>> out;
  for (const auto& m : a.markers) out[m.ns].push_back(m);
  return out;
}

// Three candidates: gain 10 planned and feasible (chosen), gain 5 planned and unreachable,
// gain 2 not planned.
mapnbv::NbvDecision threeCandidates() {
  mapnbv::NbvDecision d;
  for (int k = 0; k < 3; ++k) {
    mapnbv::CandidateEvaluation e;
    e.view.position = Eigen::Vector3d(10.0 * k, 0.0, 5.0);
    e.view.yaw = 0.5 * k;
    d.candidates.push_back(e);
  }
  d.candidates[0].gain = 10, d.candidates[0].planned = true, d.candidates[0].feasible = true;
  d.candidates[0].path.waypoints = {{-5, 0, 5}, {-2, 1, 5}, {0, 0, 5}};
  d.candidates[1].gain = 5, d.candidates[1].planned = true, d.candidates[1].feasible = false;
  d.candidates[2].gain = 2;
  d.status = mapnbv::NbvDecision::Status::kChosen;
  d.index = 0;
  d.max_gain = 10;
  return d;
}

}  // namespace

TEST(Visualization, ColourMapRunsFromLowToHighAndClamps) {
  const auto low = viz::colourMap(0.0), mid = viz::colourMap(0.5), high = viz::colourMap(1.0);
  EXPECT_FALSE(sameColour(low, high));
  EXPECT_FALSE(sameColour(low, mid));
  // viridis: dark purple (blue over red and green) to bright yellow (red and green over blue).
  EXPECT_GT(low.b, low.g);
  EXPECT_GT(high.r + high.g, 2.0f * high.b);
  const float lum_low = low.r + low.g + low.b, lum_mid = mid.r + mid.g + mid.b, lum_high = high.r + high.g + high.b;
  EXPECT_LT(lum_low, lum_mid);
  EXPECT_LT(lum_mid, lum_high);
  EXPECT_TRUE(sameColour(viz::colourMap(-3.0), low));
  EXPECT_TRUE(sameColour(viz::colourMap(7.0), high));
  EXPECT_TRUE(sameColour(viz::colourMap(std::numeric_limits<double>::quiet_NaN()), low));
  EXPECT_FLOAT_EQ(viz::colourMap(0.3, 0.25f).a, 0.25f);
}

TEST(Visualization, GainColourScalesByTheLargestGain) {
  EXPECT_TRUE(sameColour(viz::gainColour(50, 100), viz::colourMap(0.5)));
  EXPECT_TRUE(sameColour(viz::gainColour(100, 100), viz::colourMap(1.0)));
  EXPECT_TRUE(sameColour(viz::gainColour(0, 0), viz::colourMap(0.0)));  // nothing to gain anywhere
  EXPECT_FALSE(sameColour(viz::gainColour(20, 100), viz::gainColour(80, 100)));
}

TEST(Visualization, RobotPaletteIsDistinctAndRepeats) {
  const int n = viz::robotPaletteSize();
  ASSERT_GE(n, 5);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) EXPECT_FALSE(sameColour(viz::robotColour(a), viz::robotColour(b))) << a << " " << b;
  EXPECT_TRUE(sameColour(viz::robotColour(n + 1), viz::robotColour(1)));
  // Robot 0 is Okabe-Ito blue #0072B2 (make_rviz_config.py's ROBOT_PALETTE[0]).
  EXPECT_NEAR(viz::robotColour(0).r, 0x00 / 255.0, 1e-6);
  EXPECT_NEAR(viz::robotColour(0).g, 0x72 / 255.0, 1e-6);
  EXPECT_NEAR(viz::robotColour(0).b, 0xB2 / 255.0, 1e-6);
  for (int k = 0; k < n; ++k) EXPECT_FALSE(sameColour(viz::robotColour(k), viz::infeasibleColour()));
}

TEST(Visualization, ArrowOrientationFollowsYawAndPitch) {
  EXPECT_TRUE(arrowDirection(viz::viewOrientation(0.0, 0.0)).isApprox(Eigen::Vector3d::UnitX(), 1e-9));
  EXPECT_TRUE(arrowDirection(viz::viewOrientation(M_PI / 2, 0.0)).isApprox(Eigen::Vector3d::UnitY(), 1e-9));
  EXPECT_TRUE(arrowDirection(viz::viewOrientation(M_PI, 0.0)).isApprox(-Eigen::Vector3d::UnitX(), 1e-9));
  // Pitch > 0 looks down.
  const Eigen::Vector3d down = arrowDirection(viz::viewOrientation(0.0, M_PI / 6));
  EXPECT_TRUE(down.isApprox(Eigen::Vector3d(std::cos(M_PI / 6), 0.0, -std::sin(M_PI / 6)), 1e-9)) << down.transpose();
  const Eigen::Vector3d yaw_pitch = arrowDirection(viz::viewOrientation(-M_PI / 2, 0.4));
  EXPECT_TRUE(yaw_pitch.isApprox(Eigen::Vector3d(0.0, -std::cos(0.4), -std::sin(0.4)), 1e-9)) << yaw_pitch.transpose();
  // Same as the body x axis of the pose the planner flies to.
  const mapnbv::Transform pose = mapnbv::poseFromXYZYaw(Eigen::Vector3d(1, 2, 3), 2.1, -0.3);
  EXPECT_TRUE(arrowDirection(viz::viewOrientation(2.1, -0.3)).isApprox(pose.linear().col(0), 1e-9));
  // A candidate facing the object centre points at it.
  mapnbv::CandidateView v;
  v.position = Eigen::Vector3d(-20, 5, 3);
  v.yaw = mapnbv::yawFacing(v.position, Eigen::Vector3d(0, 0, 3));
  const Eigen::Vector3d towards = (Eigen::Vector3d(0, 0, 3) - v.position).normalized();
  EXPECT_TRUE(arrowDirection(viz::viewOrientation(v.yaw, v.pitch)).isApprox(towards, 1e-9));
}

TEST(Visualization, PlanMarkersColourCandidatesByGainGreyWhenInfeasible) {
  viz::PlanMarkerOptions o;
  o.robot_id = 1;
  o.round = 3;
  o.arrow_length = 2.0;
  const auto a = viz::planMarkers(threeCandidates(), Eigen::Vector3d(-5, 0, 5), o, ros::Time(2));
  ASSERT_FALSE(a.markers.empty());
  EXPECT_EQ(a.markers.front().action, Marker::DELETEALL);  // old markers never linger
  auto ns = byNamespace(a);
  ASSERT_EQ(ns["candidates"].size(), 3u);
  ASSERT_EQ(ns["gains"].size(), 3u);
  const auto& c = ns["candidates"];
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(c[k].id, k);
    EXPECT_EQ(c[k].type, Marker::ARROW);
    EXPECT_EQ(c[k].header.frame_id, "world");
    EXPECT_DOUBLE_EQ(c[k].pose.position.x, 10.0 * k);
    EXPECT_TRUE(arrowDirection(c[k].pose.orientation).isApprox(arrowDirection(viz::viewOrientation(0.5 * k, 0.0)), 1e-9));
    EXPECT_DOUBLE_EQ(c[k].scale.x, 2.0);
    EXPECT_GT(c[k].scale.y, 0.0);
    EXPECT_GT(c[k].scale.z, 0.0);
    EXPECT_EQ(ns["gains"][k].id, k);
  }
  EXPECT_TRUE(sameColour(c[0].color, viz::gainColour(10, 10)));
  EXPECT_TRUE(sameColour(c[1].color, viz::infeasibleColour()));  // planned, unreachable
  EXPECT_TRUE(sameColour(c[2].color, viz::gainColour(2, 10)));
  EXPECT_FALSE(sameColour(c[0].color, c[2].color));
  EXPECT_LT(c[2].scale.y, c[0].scale.y);  // not planned: thin
  EXPECT_EQ(ns["gains"][0].text, "10");
  EXPECT_EQ(ns["gains"][2].text, "2");
  EXPECT_TRUE(ns["candidates"][0].text.empty());  // rviz warns about text on arrows

  ASSERT_EQ(ns["chosen"].size(), 1u);
  const Marker& chosen = ns["chosen"][0];
  EXPECT_EQ(chosen.type, Marker::ARROW);
  EXPECT_TRUE(sameColour(chosen.color, viz::robotColour(1)));
  EXPECT_GT(chosen.scale.y, c[0].scale.y);  // bold
  EXPECT_GT(chosen.scale.x, c[0].scale.x);
  ASSERT_EQ(ns["path"].size(), 1u);
  const Marker& path = ns["path"][0];
  EXPECT_EQ(path.type, Marker::LINE_STRIP);
  EXPECT_TRUE(sameColour(path.color, viz::robotColour(1)));
  ASSERT_EQ(path.points.size(), 3u);  // the waypoints, which start at the robot and end at the view
  EXPECT_DOUBLE_EQ(path.points[0].x, -5.0);
  EXPECT_DOUBLE_EQ(path.points[1].y, 1.0);
  EXPECT_DOUBLE_EQ(path.points[2].x, 0.0);
  ASSERT_EQ(ns["label"].size(), 1u);
  EXPECT_NE(ns["label"][0].text.find("round 3"), std::string::npos);
}

TEST(Visualization, PlanMarkersWithoutAChosenViewOrPath) {
  viz::PlanMarkerOptions o;
  auto d = threeCandidates();
  d.candidates[0].path.waypoints.clear();  // euclidean distance: no waypoints
  auto a = viz::planMarkers(d, Eigen::Vector3d(-5, 0, 5), o, ros::Time(2));
  auto ns = byNamespace(a);
  ASSERT_EQ(ns["path"].size(), 1u);
  ASSERT_EQ(ns["path"][0].points.size(), 2u);  // straight from the robot to the view
  d.status = mapnbv::NbvDecision::Status::kNoFeasibleCandidate;
  d.index = -1;
  ns = byNamespace(viz::planMarkers(d, Eigen::Vector3d::Zero(), o, ros::Time(2)));
  EXPECT_EQ(ns["candidates"].size(), 3u);
  EXPECT_EQ(ns.count("chosen"), 0u);
  EXPECT_EQ(ns.count("path"), 0u);
  // A failed round: only the DELETEALL (the previous round's markers go).
  a = viz::planMarkers(mapnbv::NbvDecision{}, Eigen::Vector3d::Zero(), o, ros::Time(2));
  ASSERT_EQ(a.markers.size(), 1u);
  EXPECT_EQ(a.markers[0].action, Marker::DELETEALL);
}

TEST(Visualization, LinkMarkersFollowTheSubgraphs) {
  // Robots 0-1 in range of each other, 2 in range of 1 only (multi-hop), 3 far away, 4 unknown.
  const std::vector<Eigen::Vector3d> pos = {{0, 0, 0}, {8, 0, 0}, {16, 0, 0}, {100, 0, 0}, {1, 0, 0}};
  const std::vector<bool> known = {true, true, true, true, false};
  const auto a = viz::linkMarkers(pos, known, 10.0, "world", ros::Time(1), 1.0);
  EXPECT_EQ(a.markers.front().action, Marker::DELETEALL);
  auto ns = byNamespace(a);
  ASSERT_EQ(ns["links"].size(), 1u);  // robot 3 alone has no lines
  const Marker& links = ns["links"][0];
  EXPECT_EQ(links.type, Marker::LINE_LIST);
  EXPECT_EQ(links.points.size(), 4u);  // 0-1 and 1-2; 0-2 is out of range
  EXPECT_TRUE(sameColour(links.color, viz::robotColour(0, 0.8f)));
  ASSERT_EQ(ns["subgraphs"].size(), 2u);  // {0, 1, 2} and {3}; the unknown robot is left out
  EXPECT_EQ(ns["subgraphs"][0].text, "subgraph {0, 1, 2}");
  EXPECT_EQ(ns["subgraphs"][1].text, "subgraph {3}");
  EXPECT_EQ(ns["subgraphs"][0].type, Marker::TEXT_VIEW_FACING);
  // Unlimited range: everyone linked.
  ns = byNamespace(viz::linkMarkers(pos, {true, true, true, true, true}, 0.0, "world", ros::Time(1)));
  ASSERT_EQ(ns["links"].size(), 1u);
  EXPECT_EQ(ns["links"][0].points.size(), 2u * 10u);
  EXPECT_EQ(ns["subgraphs"].size(), 1u);
}

TEST(Visualization, OccupiedCellsAtTheFinestResolution) {
  octomap::OcTree tree(0.5);
  tree.updateNode(octomap::point3d(1.1f, 1.1f, 0.1f), true);
  tree.updateNode(octomap::point3d(1.1f, 1.1f, 3.1f), true);
  tree.updateNode(octomap::point3d(-4.0f, 2.0f, 1.0f), false);
  // A pruned block: all 8 children of one parent occupied.
  for (float x : {5.1f, 5.6f})
    for (float y : {5.1f, 5.6f})
      for (float z : {1.1f, 1.6f}) tree.updateNode(octomap::point3d(x, y, z), true);
  tree.prune();
  std::size_t occupied_leaves = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) occupied_leaves += tree.isNodeOccupied(*it);
  ASSERT_EQ(occupied_leaves, 3u);  // the block is one coarser leaf
  bool truncated = true;
  const mapnbv::PointCloud pts = viz::occupiedCells(tree, 0, &truncated);
  EXPECT_FALSE(truncated);
  ASSERT_EQ(pts.size(), 10u);
  std::set<std::tuple<long, long, long>> cells;
  for (const auto& p : pts) cells.insert({std::lround(p.x() * 4), std::lround(p.y() * 4), std::lround(p.z() * 4)});
  EXPECT_EQ(cells.size(), 10u);  // expanded to distinct finest cells
  EXPECT_TRUE(cells.count({std::lround(1.25 * 4), std::lround(1.25 * 4), std::lround(0.25 * 4)}));
  EXPECT_TRUE(cells.count({std::lround(5.75 * 4), std::lround(5.25 * 4), std::lround(1.75 * 4)}));
  EXPECT_EQ(viz::occupiedCells(tree, 4, &truncated).size(), 4u);
  EXPECT_TRUE(truncated);
}
