// What the planner nodelet sends for a decision: claim, flight path and planner_status fields.
#include <gtest/gtest.h>

#include <cmath>

#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/claim_encoding.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/planner_messages.h"

namespace {

// One chosen candidate (index 1 of 2) reached over a path with two turns.
mapnbv::NbvDecision chosenDecision() {
  mapnbv::NbvDecision d;
  d.status = mapnbv::NbvDecision::Status::kChosen;
  d.candidates.resize(2);
  d.index = 1;
  d.max_gain = 9;
  d.paths_planned = 2;
  d.planning_ms = 12.5;
  d.prepare_ms = 10.0;
  d.select_ms = 2.5;
  d.fallback = "why";
  mapnbv::CandidateEvaluation& e = d.candidates[1];
  e.view.position = Eigen::Vector3d(10, 0, 5);
  e.view.yaw = M_PI;
  e.view.pitch = 0.3;
  e.gain = 7;
  e.distance = 17.0;
  e.new_voxels = {mapnbv::VoxelKey(1, 2, 3), mapnbv::VoxelKey(-4, 5, 6),
                  mapnbv::VoxelKey(1 << 21, 0, 0)};  // the last one cannot be packed
  e.path.waypoints = {Eigen::Vector3d(0, 0, 5), Eigen::Vector3d(0, 10, 5), Eigen::Vector3d(10, 10, 5),
                      Eigen::Vector3d(10, 0, 5)};
  return d;
}

}  // namespace

TEST(PlannerMessages, ClaimHoldsTheChosenViewAndItsPackableVoxels) {
  const mapnbv::NbvDecision d = chosenDecision();
  const mapnbv_msgs::Claim c =
      mapnbv_ros::claimMessage(3, 4, 0.2, "world", ros::Time(7.0), &d, geometry_msgs::Pose());
  EXPECT_EQ(c.robot_id, 3u);
  EXPECT_EQ(c.round, 4u);
  EXPECT_EQ(c.header.frame_id, "world");
  EXPECT_DOUBLE_EQ(c.header.stamp.toSec(), 7.0);
  EXPECT_DOUBLE_EQ(c.voxel_size, 0.2);
  EXPECT_FALSE(c.holding);
  EXPECT_EQ(c.gain, 7u);
  ASSERT_EQ(c.voxels.size(), 2u);
  EXPECT_EQ(mapnbv::unpackVoxelKey(c.voxels[0]), mapnbv::VoxelKey(1, 2, 3));
  EXPECT_EQ(mapnbv::unpackVoxelKey(c.voxels[1]), mapnbv::VoxelKey(-4, 5, 6));
  EXPECT_DOUBLE_EQ(c.view.position.x, 10.0);
  EXPECT_NEAR(mapnbv::yawOf(mapnbv_ros::fromPose(c.view, "claim.view")), M_PI, 1e-9);
}

TEST(PlannerMessages, ClaimWithoutADecisionHoldsWhereTheRobotIs) {
  geometry_msgs::Pose here;
  here.position.x = 1.5;
  here.orientation.w = 1.0;
  const mapnbv_msgs::Claim c = mapnbv_ros::claimMessage(0, 2, 0.2, "world", ros::Time(1.0), nullptr, here);
  EXPECT_TRUE(c.holding);
  EXPECT_TRUE(c.voxels.empty());
  EXPECT_EQ(c.gain, 0u);
  EXPECT_DOUBLE_EQ(c.view.position.x, 1.5);
}

TEST(PlannerMessages, FlightFacesAlongThePathAndEndsWithTheView) {
  const mapnbv::NbvDecision d = chosenDecision();
  const nav_msgs::Path p = mapnbv_ros::flightPath(d.chosen(), "world", ros::Time(2.0));
  ASSERT_EQ(p.poses.size(), 3u);  // the start is where the robot is
  EXPECT_EQ(p.header.frame_id, "world");
  const auto pose = [&](int i) { return mapnbv_ros::fromPose(p.poses[i].pose, "path"); };
  EXPECT_NEAR(mapnbv::yawOf(pose(0)), M_PI / 2, 1e-9);  // 0,0 -> 0,10: along +y
  EXPECT_NEAR(mapnbv::yawOf(pose(1)), 0.0, 1e-9);       // -> 10,10: along +x
  EXPECT_NEAR(std::abs(mapnbv::yawOf(pose(2))), M_PI, 1e-9);  // the view's yaw at the end
  EXPECT_TRUE(pose(2).translation().isApprox(Eigen::Vector3d(10, 0, 5)));
  // The camera pitch only at the view: the body flies level (poseFromXYZYaw's pitch).
  EXPECT_TRUE(pose(2).isApprox(mapnbv::poseFromXYZYaw(Eigen::Vector3d(10, 0, 5), M_PI, 0.3), 1e-9));
  EXPECT_TRUE(pose(1).isApprox(mapnbv::poseFromXYZYaw(Eigen::Vector3d(10, 10, 5), 0.0, 0.0), 1e-9));
  mapnbv::CandidateEvaluation there = d.chosen();
  there.path.waypoints = {Eigen::Vector3d(10, 0, 5)};
  EXPECT_TRUE(mapnbv_ros::flightPath(there, "world", ros::Time(2.0)).poses.empty());
}

TEST(PlannerMessages, StatusCarriesTheDecision) {
  mapnbv_msgs::PlannerStatus s;
  mapnbv_ros::fillDecision(chosenDecision(), &s);
  EXPECT_EQ(s.view_index, 1);
  EXPECT_EQ(s.gain, 7u);
  EXPECT_EQ(s.max_gain, 9u);
  EXPECT_DOUBLE_EQ(s.path_length, 17.0);
  EXPECT_DOUBLE_EQ(s.view.x, 10.0);
  EXPECT_DOUBLE_EQ(s.prepare_ms, 10.0);
  EXPECT_DOUBLE_EQ(s.select_ms, 2.5);
  EXPECT_EQ(s.candidates, 2u);
  EXPECT_EQ(s.paths_planned, 2u);
  EXPECT_EQ(s.fallback, "why");
  mapnbv::NbvDecision none = chosenDecision();
  none.status = mapnbv::NbvDecision::Status::kNoFeasibleCandidate;
  mapnbv_msgs::PlannerStatus t;
  mapnbv_ros::fillDecision(none, &t);
  EXPECT_EQ(t.view_index, -1);
  EXPECT_EQ(t.gain, 0u);
  EXPECT_EQ(t.max_gain, 9u);
}
