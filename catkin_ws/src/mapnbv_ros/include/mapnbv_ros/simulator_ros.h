#pragma once
// ROS front end of mapnbv::Simulator: one process serving N robots in namespaces robot_<i>.
// Runs on simulated time: /clock advances only while the simulation has something to do
// (robots flying, captures pending), never paced by the wall clock.
//
// Per robot (namespace robot_<i>):
//   publishes  camera/depth/image_raw (32FC1 m), camera/label/image_raw (mono8 mapnbv::Label),
//              camera/depth/camera_info, state (mapnbv_msgs/RobotState), distance_flown (Float64),
//              flown_path (latched nav_msgs/Path in the world frame: a pose every
//              ~flown_path_spacing m flown, plus every arrival; at most ~flown_path_max_poses),
//              tf world -> robot_<i>/base_link, robot_<i>/base_link -> robot_<i>/gimbal (the
//              camera gimbal's pitch, pitched view spaces), static robot_<i>/gimbal ->
//              robot_<i>/camera_optical (the camera mount)
//   subscribes goal_view (geometry_msgs/PoseStamped, world), goal_path (nav_msgs/Path, world),
//              capture (std_msgs/Empty)
// Global: /clock, ~ground_truth (latched PointCloud2, evaluation only), ~target_info (latched).
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_msgs/TFMessage.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "mapnbv/sim/simulator.h"

namespace mapnbv_ros {

struct SimulatorRosConfig {
  std::string config_file;
  std::string world_frame = "world";
  std::string robot_prefix = "robot_";
  bool capture_on_start = true;
  bool capture_on_arrival = true;
  double start_timeout = 30.0;  // wall s to wait for camera subscribers before the first capture
  double start_settle = 1.0;    // wall s for the other connections (team topics) to come up
  double flown_path_spacing = 0.5;  // m between the poses of flown_path
  int flown_path_max_poses = 5000;  // beyond, every other pose is dropped
};

class SimulatorRos {
 public:
  // Throws mapnbv::InputError (naming the file or key) on bad configuration.
  SimulatorRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~SimulatorRos();
  void start();  // spawns the simulation thread

 private:
  struct RobotIo {
    ros::Publisher depth, labels, info, state, distance, flown_path;
    nav_msgs::Path flown;
    ros::Subscriber goal_view, goal_path, capture;
    std::string ns, base_frame, gimbal_frame, camera_frame;
  };
  struct Command {
    enum Kind { kPath, kCapture } kind;
    int robot;
    std::vector<mapnbv::Waypoint> path;
  };

  void onGoalView(int id, const geometry_msgs::PoseStamped::ConstPtr& msg);
  void onGoalPath(int id, const nav_msgs::Path::ConstPtr& msg);
  void onCapture(int id);
  void push(Command c);
  void loop();
  ros::Time now() const;
  void publishClock();
  void publishPoses(bool record = true);
  void stepOnce();  // one time step: clock, poses, arrivals
  void publishState(int id);
  // Appends the robot's pose to flown_path when it has moved flown_path_spacing since the last
  // pose (`arrived`: any move counts) and publishes it.
  void recordFlown(int id, bool arrived);
  void captureAndPublish(int id);
  bool toWaypoint(const geometry_msgs::PoseStamped& p, const std::string& what, mapnbv::Waypoint* w) const;

  ros::NodeHandle nh_, pnh_;
  SimulatorRosConfig cfg_;
  std::unique_ptr<mapnbv::Simulator> sim_;
  std::vector<RobotIo> io_;
  ros::Publisher clock_pub_, ground_truth_pub_, target_info_pub_;
  // /tf with a deep queue: a flight publishes one message per time step in a burst, faster than
  // a busy listener reads; tf2_ros::TransformBroadcaster's 100 messages then drop the oldest,
  // and a capture whose own transform was dropped gets an interpolated (wrong) pose.
  static constexpr std::uint32_t kTfQueueSize = 20000;
  ros::Publisher tf_pub_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Command> commands_;
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::vector<ros::Time> tf_stamps_;  // last stamp each robot's tf was sent with
};

}  // namespace mapnbv_ros
