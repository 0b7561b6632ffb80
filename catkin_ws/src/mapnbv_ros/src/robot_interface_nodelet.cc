// Robot interface nodelet (per real robot): what the simulator does for a simulated robot. It
// connects the planner and perception to a flight stack and a streaming depth camera:
//  - the robot's pose from nav_msgs/Odometry (~pose_source: odometry; with ~publish_tf it is
//    also broadcast as tf world_frame -> ~base_frame for perception) or from tf
//    (~pose_source: tf, world_frame -> ~base_frame at ~tf_rate);
//  - the planner's goal_path / goal_view go to the flight stack as flight/path (nav_msgs/Path)
//    and flight/goal (geometry_msgs/PoseStamped, the view; its pitch is the camera gimbal's,
//    also on flight/gimbal_pitch as std_msgs/Float64 radians, > 0 looks down);
//  - arrival: within ~arrival_tolerance metres of the goal for ~settle_time seconds;
//  - a capture (at the start, on arrival, or on the planner's capture request) forwards the
//    first camera frame stamped after it from camera_in/... to camera/... (depth 16UC1 mm or
//    32FC1 m, camera_info, and with ~use_mask a mono8 mask), where depth segmentation takes it;
//  - state (mapnbv_msgs/RobotState): pose, distance flown, moving, captures, as the simulator
//    publishes it, so the planner cannot tell the two apart.
// Hostile input (NaN poses, goals in another frame or absurdly far, frames whose stamps go
// backwards) is logged and ignored; the robot keeps its last good state.
#include <geometry_msgs/PoseStamped.h>
#include <mapnbv_msgs/RobotState.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>

#include <cmath>
#include <memory>
#include <mutex>

#include "mapnbv/common/transforms.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/ros_params.h"
#include "mapnbv_ros/tf_listener.h"

namespace mapnbv_ros {

class RobotInterfaceNodelet : public nodelet::Nodelet {
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    try {
      mapnbv::ConfigReader p = paramReader(getPrivateNodeHandle());
      p.require("robot_id", &robot_id_);
      p.get("world_frame", &world_frame_);
      p.get("base_frame", &base_frame_);
      p.get("pose_source", &pose_source_);
      p.get("tf_rate", &tf_rate_);
      p.get("arrival_tolerance", &arrival_tolerance_);
      p.get("settle_time", &settle_time_);
      p.get("max_goal_distance", &max_goal_distance_);
      p.get("use_mask", &use_mask_);
      p.get("publish_tf", &publish_tf_);
      p.rejectUnknownKeys();
      p.checkNonNegative("robot_id", robot_id_);
      p.checkOneOf("pose_source", pose_source_, {"odometry", "tf"});
      p.checkPositive("tf_rate", tf_rate_);
      p.checkPositive("arrival_tolerance", arrival_tolerance_);
      p.checkNonNegative("settle_time", settle_time_);
      p.checkPositive("max_goal_distance", max_goal_distance_);
      if (base_frame_.empty()) base_frame_ = "robot_" + std::to_string(robot_id_) + "/base_link";
    } catch (const mapnbv::InputError& e) {
      NODELET_FATAL("robot interface: %s", e.what());
      throw;
    }
    state_pub_ = nh.advertise<mapnbv_msgs::RobotState>("state", 10, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("flight/path", 1, true);
    goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("flight/goal", 1, true);
    gimbal_pub_ = nh.advertise<std_msgs::Float64>("flight/gimbal_pitch", 1, true);
    depth_pub_ = nh.advertise<sensor_msgs::Image>("camera/depth/image_raw", 2);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 2);
    if (use_mask_) mask_pub_ = nh.advertise<sensor_msgs::Image>("camera/label/image_raw", 2);
    subs_.push_back(nh.subscribe<nav_msgs::Path>("goal_path", 2, [this](const nav_msgs::Path::ConstPtr& m) { onPath(*m); }));
    subs_.push_back(nh.subscribe<geometry_msgs::PoseStamped>("goal_view", 2, [this](const geometry_msgs::PoseStamped::ConstPtr& m) {
      nav_msgs::Path p;
      p.header = m->header;
      p.poses.push_back(*m);
      onPath(p);
    }));
    subs_.push_back(nh.subscribe<std_msgs::Empty>("capture", 2, [this](const std_msgs::Empty::ConstPtr&) {
      std::lock_guard<std::mutex> l(mutex_);
      requestCapture("capture request");
    }));
    subs_.push_back(nh.subscribe<sensor_msgs::Image>("camera_in/depth/image_raw", 2,
                                                     [this](const sensor_msgs::Image::ConstPtr& m) { onDepth(m); }));
    subs_.push_back(nh.subscribe<sensor_msgs::CameraInfo>("camera_in/depth/camera_info", 2,
                                                          [this](const sensor_msgs::CameraInfo::ConstPtr& m) {
                                                            std::lock_guard<std::mutex> l(mutex_);
                                                            info_ = m;
                                                          }));
    if (use_mask_)
      subs_.push_back(nh.subscribe<sensor_msgs::Image>("camera_in/label/image_raw", 2, [this](const sensor_msgs::Image::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex_);
        mask_ = m;
      }));
    if (pose_source_ == "odometry") {
      subs_.push_back(nh.subscribe<nav_msgs::Odometry>("odometry", 10, [this](const nav_msgs::Odometry::ConstPtr& m) {
        if (!m->header.frame_id.empty() && m->header.frame_id != world_frame_) {
          NODELET_ERROR_THROTTLE(5.0, "robot interface: odometry in frame '%s', expected '%s'; ignored",
                                 m->header.frame_id.c_str(), world_frame_.c_str());
          return;
        }
        if (onPose(m->pose.pose, m->header.stamp, "odometry.pose") && publish_tf_) {
          geometry_msgs::TransformStamped t;
          t.header.stamp = m->header.stamp;
          t.header.frame_id = world_frame_;
          t.child_frame_id = base_frame_;
          t.transform.translation.x = m->pose.pose.position.x;
          t.transform.translation.y = m->pose.pose.position.y;
          t.transform.translation.z = m->pose.pose.position.z;
          t.transform.rotation = m->pose.pose.orientation;
          tf_broadcaster_.sendTransform(t);
        }
      }));
    } else {
      tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
      tf_listener_ = std::make_unique<TfListener>(*tf_buffer_, nh);  // keeps up with the simulator's steps
      tf_timer_ = nh.createWallTimer(ros::WallDuration(1.0 / tf_rate_), [this](const ros::WallTimerEvent&) {
        geometry_msgs::TransformStamped t;
        try {
          t = tf_buffer_->lookupTransform(world_frame_, base_frame_, ros::Time(0));
        } catch (const tf2::TransformException& e) {
          NODELET_WARN_THROTTLE(10.0, "robot interface: no pose yet (%s)", e.what());
          return;
        }
        geometry_msgs::Pose p;
        p.position.x = t.transform.translation.x;
        p.position.y = t.transform.translation.y;
        p.position.z = t.transform.translation.z;
        p.orientation = t.transform.rotation;
        onPose(p, t.header.stamp, "tf " + world_frame_ + " -> " + base_frame_);
      });
    }
    NODELET_INFO("robot interface for robot %d: pose from %s, arrival within %.2f m for %.2f s", robot_id_,
                 pose_source_.c_str(), arrival_tolerance_, settle_time_);
  }

  // True when the pose was taken.
  bool onPose(const geometry_msgs::Pose& pose, const ros::Time& stamp, const std::string& what) {
    std::lock_guard<std::mutex> l(mutex_);
    mapnbv::Transform T;
    try {
      T = fromPose(pose, what);
    } catch (const mapnbv::InputError& e) {
      NODELET_ERROR_THROTTLE(5.0, "robot interface: %s; ignored (keeping the last good pose)", e.what());
      return false;
    }
    if (have_pose_ && stamp < pose_stamp_) {
      NODELET_WARN_THROTTLE(5.0, "robot interface: %s stamped %.3f is older than the last (%.3f); ignored", what.c_str(),
                            stamp.toSec(), pose_stamp_.toSec());
      return false;
    }
    if (have_pose_) distance_ += (T.translation() - pose_.translation()).norm();
    pose_ = T;
    pose_stamp_ = stamp;
    const bool first = !have_pose_;
    have_pose_ = true;
    if (first) requestCapture("start");  // the mission starts with a capture where the robot is
    if (moving_) {
      const double d = (T.translation() - goal_).norm();
      const ros::Time now = ros::Time::now();
      if (d > arrival_tolerance_) {
        within_since_ = ros::Time();
      } else if (within_since_.isZero()) {
        within_since_ = now;
      } else if ((now - within_since_).toSec() >= settle_time_) {
        moving_ = false;
        requestCapture("arrival");
      }
    }
    publishState();
    return true;
  }

  void onPath(const nav_msgs::Path& path) {
    std::lock_guard<std::mutex> l(mutex_);
    if (!have_pose_) {
      NODELET_ERROR("robot interface: goal received before any pose; ignored");
      return;
    }
    if (path.poses.empty()) {
      NODELET_ERROR("robot interface: empty goal path; ignored");
      return;
    }
    mapnbv::Transform last;
    for (std::size_t k = 0; k < path.poses.size(); ++k) {
      const std::string frame = path.poses[k].header.frame_id.empty() ? path.header.frame_id : path.poses[k].header.frame_id;
      const std::string what = "goal_path.poses[" + std::to_string(k) + "]";
      if (!frame.empty() && frame != world_frame_) {
        NODELET_ERROR("robot interface: %s is in frame '%s', expected '%s'; goal ignored", what.c_str(), frame.c_str(),
                      world_frame_.c_str());
        return;
      }
      try {
        last = fromPose(path.poses[k].pose, what);
      } catch (const mapnbv::InputError& e) {
        NODELET_ERROR("robot interface: %s; goal ignored", e.what());
        return;
      }
      if ((last.translation() - pose_.translation()).norm() > max_goal_distance_) {
        NODELET_ERROR("robot interface: %s is %.0f m away (max_goal_distance %.0f m); goal ignored", what.c_str(),
                      (last.translation() - pose_.translation()).norm(), max_goal_distance_);
        return;
      }
    }
    goal_ = last.translation();
    const Eigen::Vector3d x = last.linear().col(0);
    const double pitch = std::atan2(-x.z(), x.head<2>().norm());
    nav_msgs::Path out = path;
    out.header.frame_id = world_frame_;
    out.header.stamp = ros::Time::now();
    path_pub_.publish(out);
    geometry_msgs::PoseStamped g = path.poses.back();
    g.header.frame_id = world_frame_;
    g.header.stamp = out.header.stamp;
    goal_pub_.publish(g);
    std_msgs::Float64 gp;
    gp.data = pitch;
    gimbal_pub_.publish(gp);
    moving_ = true;
    within_since_ = ros::Time();
    publishState();
  }

  // The next camera frame stamped at or after now is forwarded (lock held).
  void requestCapture(const char* why) {
    capture_after_ = ros::Time::now();
    capture_pending_ = true;
    NODELET_DEBUG("robot interface %d: capture (%s)", robot_id_, why);
  }

  void onDepth(const sensor_msgs::Image::ConstPtr& depth) {
    std::lock_guard<std::mutex> l(mutex_);
    if (!capture_pending_ || depth->header.stamp < capture_after_) return;
    if (!info_) {
      NODELET_WARN_THROTTLE(5.0, "robot interface: depth image but no camera_info yet; waiting");
      return;
    }
    if (use_mask_ && (!mask_ || mask_->header.stamp != depth->header.stamp)) return;  // wait for the matching mask
    // Depth segmentation pairs depth, mask and camera_info by stamp: give them the depth's.
    sensor_msgs::CameraInfo info = *info_;
    info.header.stamp = depth->header.stamp;
    if (info.header.frame_id.empty()) info.header.frame_id = depth->header.frame_id;
    info_pub_.publish(info);
    if (use_mask_) mask_pub_.publish(mask_);
    depth_pub_.publish(depth);
    capture_pending_ = false;
    ++captures_;
    publishState();
  }

  void publishState() {  // lock held
    mapnbv_msgs::RobotState s;
    s.header.stamp = ros::Time::now();
    s.header.frame_id = world_frame_;
    s.robot_id = robot_id_;
    s.pose = toPose(pose_);
    s.distance_flown = distance_;
    s.moving = moving_ || capture_pending_;
    s.captures = captures_;
    state_pub_.publish(s);
  }

  int robot_id_ = 0;
  std::string world_frame_ = "world", base_frame_, pose_source_ = "odometry";
  double tf_rate_ = 20.0, arrival_tolerance_ = 0.3, settle_time_ = 0.5, max_goal_distance_ = 10000.0;
  bool use_mask_ = false, publish_tf_ = false;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher state_pub_, path_pub_, goal_pub_, gimbal_pub_, depth_pub_, info_pub_, mask_pub_;
  std::vector<ros::Subscriber> subs_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<TfListener> tf_listener_;
  ros::WallTimer tf_timer_;
  std::mutex mutex_;
  // Guarded by mutex_:
  mapnbv::Transform pose_ = mapnbv::Transform::Identity();
  ros::Time pose_stamp_, within_since_, capture_after_;
  bool have_pose_ = false, moving_ = false, capture_pending_ = false;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  double distance_ = 0.0;
  std::uint64_t captures_ = 0;
  sensor_msgs::CameraInfo::ConstPtr info_;
  sensor_msgs::Image::ConstPtr mask_;
};

}  // namespace mapnbv_ros

PLUGINLIB_EXPORT_CLASS(mapnbv_ros::RobotInterfaceNodelet, nodelet::Nodelet)
