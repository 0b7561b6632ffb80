#pragma once
// What the planner nodelet sends, built from a decision: its claim (the voxels the chosen view
// will see, for the higher IDs), the flight to the chosen view, and the decision's part of
// planner_status. Pure functions of their arguments (tested in test_planner_messages).
#include <geometry_msgs/Pose.h>
#include <mapnbv_msgs/Claim.h>
#include <mapnbv_msgs/PlannerStatus.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>

#include <string>

#include "mapnbv/planning/nbv_planner.h"

namespace mapnbv_ros {

// The claim of robot `robot_id` for `round`: the chosen view and its new voxels (keys beyond the
// packable range are left out), or, without a decision (`d` null), a hold at `holding_pose`.
mapnbv_msgs::Claim claimMessage(int robot_id, int round, double voxel_size, const std::string& frame,
                                const ros::Time& stamp, const mapnbv::NbvDecision* d,
                                const geometry_msgs::Pose& holding_pose);

// The flight to the chosen view along its planned path (the start left out): facing along the
// flight until the last waypoint, which takes the view's yaw and camera pitch. Empty when the
// robot is already there.
nav_msgs::Path flightPath(const mapnbv::CandidateEvaluation& chosen, const std::string& frame, const ros::Time& stamp);

// The decision's fields of planner_status (gains, times, candidates, paths, fallback, and the
// chosen view where one was chosen; view_index -1 otherwise).
void fillDecision(const mapnbv::NbvDecision& d, mapnbv_msgs::PlannerStatus* status);

}  // namespace mapnbv_ros
