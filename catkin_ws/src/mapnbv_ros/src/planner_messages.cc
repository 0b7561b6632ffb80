#include "mapnbv_ros/planner_messages.h"

#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/claim_encoding.h"
#include "mapnbv_ros/conversions.h"

namespace mapnbv_ros {

mapnbv_msgs::Claim claimMessage(int robot_id, int round, double voxel_size, const std::string& frame,
                                const ros::Time& stamp, const mapnbv::NbvDecision* d,
                                const geometry_msgs::Pose& holding_pose) {
  mapnbv_msgs::Claim c;
  c.header.stamp = stamp;
  c.header.frame_id = frame;
  c.robot_id = robot_id;
  c.round = round;
  c.voxel_size = voxel_size;
  c.holding = d == nullptr;
  if (!d) {
    c.view = holding_pose;
    return c;
  }
  const auto& e = d->chosen();
  c.view = toPose(e.view.pose());
  c.gain = static_cast<std::uint32_t>(e.gain);
  c.voxels.reserve(e.new_voxels.size());
  for (const auto& k : e.new_voxels)
    if (mapnbv::packableKey(k)) c.voxels.push_back(mapnbv::packVoxelKey(k));
  return c;
}

nav_msgs::Path flightPath(const mapnbv::CandidateEvaluation& chosen, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  const auto& w = chosen.path.waypoints;
  for (size_t i = 1; i < w.size(); ++i) {
    geometry_msgs::PoseStamped ps;
    ps.header = path.header;
    const bool last = i + 1 == w.size();
    const double yaw = last ? chosen.view.yaw : mapnbv::yawFacing(w[i - 1], w[i]);
    ps.pose = toPose(mapnbv::poseFromXYZYaw(w[i], yaw, last ? chosen.view.pitch : 0.0));  // pitch: the camera gimbal
    path.poses.push_back(ps);
  }
  return path;
}

void fillDecision(const mapnbv::NbvDecision& d, mapnbv_msgs::PlannerStatus* s) {
  s->max_gain = static_cast<std::uint32_t>(d.max_gain);
  s->planning_ms = d.planning_ms;
  s->prepare_ms = d.prepare_ms;
  s->select_ms = d.select_ms;
  s->candidates = static_cast<std::uint32_t>(d.candidates.size());
  s->paths_planned = d.paths_planned;
  s->fallback = d.fallback;
  s->view_index = -1;
  if (d.status != mapnbv::NbvDecision::Status::kChosen) return;
  s->gain = static_cast<std::uint32_t>(d.chosen().gain);
  s->path_length = d.chosen().distance;
  s->view_index = d.index;
  s->view.x = d.chosen().view.position.x();
  s->view.y = d.chosen().view.position.y();
  s->view.z = d.chosen().view.position.z();
}

}  // namespace mapnbv_ros
