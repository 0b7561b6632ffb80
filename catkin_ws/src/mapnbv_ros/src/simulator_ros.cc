#include "mapnbv_ros/simulator_ros.h"

#include <mapnbv_msgs/RobotState.h>
#include <mapnbv_msgs/TargetInfo.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>

#include <cmath>

#include "mapnbv/common/transforms.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/ros_params.h"

namespace mapnbv_ros {

namespace {
// ROS treats time 0 as "unset": simulated time starts at this offset.
constexpr double kTimeOffset = 1.0;
}

SimulatorRos::SimulatorRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  mapnbv::ConfigReader params = paramReader(pnh_);
  params.require("config_file", &cfg_.config_file);
  params.get("world_frame", &cfg_.world_frame);
  params.get("robot_prefix", &cfg_.robot_prefix);
  params.get("capture_on_start", &cfg_.capture_on_start);
  params.get("capture_on_arrival", &cfg_.capture_on_arrival);
  params.get("start_timeout", &cfg_.start_timeout);
  params.get("start_settle", &cfg_.start_settle);
  params.get("flown_path_spacing", &cfg_.flown_path_spacing);
  params.get("flown_path_max_poses", &cfg_.flown_path_max_poses);
  // Launch-time overrides of the simulator YAML.
  int num_robots = -1, seed = -1;
  std::string motion_mode;
  params.get("num_robots", &num_robots);
  params.get("seed", &seed);
  params.get("motion_mode", &motion_mode);
  params.rejectUnknownKeys();
  params.checkPositive("flown_path_spacing", cfg_.flown_path_spacing);
  params.checkRange("flown_path_max_poses", cfg_.flown_path_max_poses, 2, 10000000);

  mapnbv::SimulatorConfig sc = mapnbv::SimulatorConfig::fromFile(cfg_.config_file);
  if (num_robots != -1) {
    params.checkRange("num_robots", num_robots, 1, 1000);
    sc.num_robots = num_robots;
    if (!sc.initial_poses.empty() && static_cast<int>(sc.initial_poses.size()) != num_robots)
      params.fail("num_robots", "disagrees with the " + std::to_string(sc.initial_poses.size()) +
                                    " robots.initial_poses in " + cfg_.config_file);
  }
  if (seed != -1) {
    params.checkNonNegative("seed", seed);
    sc.seed = static_cast<std::uint64_t>(seed);
  }
  if (!motion_mode.empty()) {
    params.checkOneOf("motion_mode", motion_mode, {"teleport", "fly"});
    sc.motion_mode = motion_mode;
  }
  const ros::WallTime t0 = ros::WallTime::now();
  sim_ = std::make_unique<mapnbv::Simulator>(sc);
  ROS_INFO("simulator: %d robots, %s mode, target %s (%zu triangles in scene, size %.2f m), %zu ground-truth "
           "samples, loaded in %.2f s",
           sim_->numRobots(), sc.motion_mode.c_str(), sc.scene.target.mesh.c_str(), sim_->scene().rayCaster().numTriangles(),
           sim_->scene().targetSize(), sim_->scene().groundTruth().size(), (ros::WallTime::now() - t0).toSec());

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", kTfQueueSize);
  ground_truth_pub_ = pnh_.advertise<sensor_msgs::PointCloud2>("ground_truth", 1, true);
  target_info_pub_ = pnh_.advertise<mapnbv_msgs::TargetInfo>("target_info", 1, true);
  io_.resize(sim_->numRobots());
  std::vector<geometry_msgs::TransformStamped> statics;
  for (int i = 0; i < sim_->numRobots(); ++i) {
    RobotIo& r = io_[i];
    r.ns = cfg_.robot_prefix + std::to_string(i);
    r.base_frame = r.ns + "/base_link";
    r.gimbal_frame = r.ns + "/gimbal";
    r.camera_frame = r.ns + "/camera_optical";
    ros::NodeHandle rn(nh_, r.ns);
    r.depth = rn.advertise<sensor_msgs::Image>("camera/depth/image_raw", 4);
    r.labels = rn.advertise<sensor_msgs::Image>("camera/label/image_raw", 4);
    r.info = rn.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 4);
    r.state = rn.advertise<mapnbv_msgs::RobotState>("state", 10, true);
    r.distance = rn.advertise<std_msgs::Float64>("distance_flown", 10, true);
    r.flown_path = rn.advertise<nav_msgs::Path>("flown_path", 1, true);
    r.flown.header.frame_id = cfg_.world_frame;
    r.goal_view = rn.subscribe<geometry_msgs::PoseStamped>("goal_view", 10, [this, i](const geometry_msgs::PoseStamped::ConstPtr& m) { onGoalView(i, m); });
    r.goal_path = rn.subscribe<nav_msgs::Path>("goal_path", 10, [this, i](const nav_msgs::Path::ConstPtr& m) { onGoalPath(i, m); });
    r.capture = rn.subscribe<std_msgs::Empty>("capture", 10, [this, i](const std_msgs::Empty::ConstPtr&) { onCapture(i); });
    geometry_msgs::TransformStamped s;
    s.header.frame_id = r.gimbal_frame;
    s.child_frame_id = r.camera_frame;
    s.transform = toTransform(sim_->baseToCamera());
    statics.push_back(s);
  }
  static_tf_.sendTransform(statics);
}

SimulatorRos::~SimulatorRos() {
  running_ = false;
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

ros::Time SimulatorRos::now() const { return ros::Time(kTimeOffset + sim_->time()); }

void SimulatorRos::start() {
  publishClock();
  ground_truth_pub_.publish(toPointCloud2(sim_->scene().groundTruth(), cfg_.world_frame, now()));
  mapnbv_msgs::TargetInfo info;
  info.header.frame_id = cfg_.world_frame;
  info.header.stamp = now();
  const auto& b = sim_->scene().targetBounds();
  info.bbox_min.x = b.min().x(), info.bbox_min.y = b.min().y(), info.bbox_min.z = b.min().z();
  info.bbox_max.x = b.max().x(), info.bbox_max.y = b.max().y(), info.bbox_max.z = b.max().z();
  info.size = sim_->scene().targetSize();
  info.mesh = sim_->config().scene.target.mesh;
  target_info_pub_.publish(info);
  publishPoses(/*record=*/false);
  for (int i = 0; i < sim_->numRobots(); ++i) {
    publishState(i);
    recordFlown(i, true);
  }
  running_ = true;
  thread_ = std::thread([this] {
    if (cfg_.capture_on_start) {
      // Images published before perception has connected are lost: wait for subscribers on
      // every robot's camera (up to start_timeout wall seconds), then let connections settle.
      const ros::WallTime t0 = ros::WallTime::now();
      auto connected = [this] {
        for (const auto& r : io_)
          if (r.depth.getNumSubscribers() == 0 || r.info.getNumSubscribers() == 0) return false;
        return true;
      };
      while (running_ && ros::ok() && !connected() && (ros::WallTime::now() - t0).toSec() < cfg_.start_timeout)
        ros::WallDuration(0.05).sleep();
      if (!connected())
        ROS_WARN("simulator: not every robot's camera has a subscriber after %.0f s; capturing anyway", cfg_.start_timeout);
      ros::WallDuration(cfg_.start_settle).sleep();
      for (int i = 0; i < sim_->numRobots(); ++i) push({Command::kCapture, i, {}});
    }
    loop();
  });
}

bool SimulatorRos::toWaypoint(const geometry_msgs::PoseStamped& p, const std::string& what, mapnbv::Waypoint* w) const {
  if (!p.header.frame_id.empty() && p.header.frame_id != cfg_.world_frame) {
    ROS_ERROR("simulator: %s is in frame '%s', expected '%s'; ignored", what.c_str(), p.header.frame_id.c_str(),
              cfg_.world_frame.c_str());
    return false;
  }
  try {
    const mapnbv::Transform t = fromPose(p.pose, what);
    w->position = t.translation();
    w->yaw = mapnbv::yawOf(t);
    // A pitched goal orientation (pitched view spaces) points the camera gimbal; the body stays level.
    const Eigen::Vector3d x = t.linear().col(0);
    w->pitch = std::atan2(-x.z(), x.head<2>().norm());
  } catch (const mapnbv::InputError& e) {
    ROS_ERROR("simulator: %s; ignored", e.what());
    return false;
  }
  return true;
}

void SimulatorRos::onGoalView(int id, const geometry_msgs::PoseStamped::ConstPtr& msg) {
  mapnbv::Waypoint w;
  if (!toWaypoint(*msg, io_[id].ns + "/goal_view", &w)) return;
  push({Command::kPath, id, {w}});
}

void SimulatorRos::onGoalPath(int id, const nav_msgs::Path::ConstPtr& msg) {
  std::vector<mapnbv::Waypoint> path;
  for (std::size_t k = 0; k < msg->poses.size(); ++k) {
    mapnbv::Waypoint w;
    geometry_msgs::PoseStamped p = msg->poses[k];
    if (p.header.frame_id.empty()) p.header.frame_id = msg->header.frame_id;
    if (!toWaypoint(p, io_[id].ns + "/goal_path.poses[" + std::to_string(k) + "]", &w)) return;
    path.push_back(w);
  }
  if (path.empty()) {
    ROS_WARN("simulator: %s/goal_path is empty; ignored", io_[id].ns.c_str());
    return;
  }
  push({Command::kPath, id, path});
}

void SimulatorRos::onCapture(int id) { push({Command::kCapture, id, {}}); }

void SimulatorRos::push(Command c) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands_.push_back(std::move(c));
  }
  cv_.notify_all();
}

void SimulatorRos::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = now();
  clock_pub_.publish(c);
}

void SimulatorRos::publishPoses(bool record) {
  // Poses only change when simulated time advances: one transform per robot and stamp (tf2
  // warns about repeated stamps). The very first publication (before anyone listens) is not
  // recorded, so the first captures send their transforms again.
  std::vector<geometry_msgs::TransformStamped> tfs;
  if (tf_stamps_.size() != static_cast<size_t>(sim_->numRobots())) tf_stamps_.assign(sim_->numRobots(), ros::Time());
  for (int i = 0; i < sim_->numRobots(); ++i) {
    if (record && tf_stamps_[i] == now()) continue;
    if (record) tf_stamps_[i] = now();
    geometry_msgs::TransformStamped t;
    t.header.frame_id = cfg_.world_frame;
    t.header.stamp = now();
    t.child_frame_id = io_[i].base_frame;
    t.transform = toTransform(sim_->robot(i).pose);
    tfs.push_back(t);
    // The gimbal: the camera's pitch on top of the level body (the simulator's capture pose is
    // base * Ry(gimbal_pitch) * base_to_camera), so images of pitched views get their pose.
    t.header.frame_id = io_[i].base_frame;
    t.child_frame_id = io_[i].gimbal_frame;
    t.transform = toTransform(mapnbv::Transform(Eigen::AngleAxisd(sim_->robot(i).gimbal_pitch, Eigen::Vector3d::UnitY())));
    tfs.push_back(t);
  }
  if (tfs.empty()) return;
  tf2_msgs::TFMessage m;
  m.transforms = std::move(tfs);
  tf_pub_.publish(m);
}

void SimulatorRos::publishState(int id) {
  const mapnbv::RobotStatus& s = sim_->robot(id);
  mapnbv_msgs::RobotState m;
  m.header.frame_id = cfg_.world_frame;
  m.header.stamp = now();
  m.robot_id = id;
  m.pose = toPose(s.pose);
  m.distance_flown = s.distance_flown;
  m.moving = s.moving;
  m.captures = s.captures;
  m.collisions = s.collisions;
  io_[id].state.publish(m);
  std_msgs::Float64 d;
  d.data = s.distance_flown;
  io_[id].distance.publish(d);
}

void SimulatorRos::recordFlown(int id, bool arrived) {
  nav_msgs::Path& path = io_[id].flown;
  const mapnbv::Transform& pose = sim_->robot(id).pose;
  if (!path.poses.empty()) {
    const auto& last = path.poses.back().pose.position;
    const double moved = (pose.translation() - Eigen::Vector3d(last.x, last.y, last.z)).norm();
    if (moved < (arrived ? 1e-3 : cfg_.flown_path_spacing)) return;
  }
  geometry_msgs::PoseStamped p;
  p.header.frame_id = cfg_.world_frame;
  p.header.stamp = now();
  p.pose = toPose(pose);
  path.poses.push_back(p);
  if (static_cast<int>(path.poses.size()) > cfg_.flown_path_max_poses) {
    // Bounded: keep every other pose (the first and the newest stay).
    std::vector<geometry_msgs::PoseStamped> kept;
    for (std::size_t k = 0; k + 1 < path.poses.size(); k += 2) kept.push_back(path.poses[k]);
    kept.push_back(path.poses.back());
    path.poses.swap(kept);
  }
  path.header.stamp = now();
  io_[id].flown_path.publish(path);
}

void SimulatorRos::captureAndPublish(int id) {
  const mapnbv::Capture c = sim_->capture(id);
  if (c.inside_geometry)
    ROS_WARN("simulator: %s camera is inside the scene geometry: empty capture", io_[id].ns.c_str());
  const ros::Time stamp = now();
  publishPoses();  // tf at the capture stamp first, so segmentation can look it up
  io_[id].info.publish(toCameraInfo(sim_->camera(), io_[id].camera_frame, stamp));
  io_[id].labels.publish(toImage(c.labels, io_[id].camera_frame, stamp));
  io_[id].depth.publish(toImage(c.depth, io_[id].camera_frame, stamp));
  publishState(id);
}

void SimulatorRos::loop() {
  while (running_ && ros::ok()) {
    std::deque<Command> batch;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      bool moving = false;
      for (int i = 0; i < sim_->numRobots(); ++i) moving |= sim_->robot(i).moving;
      if (commands_.empty() && !moving) {
        // Idle: wait for a command. Simulated time stands still meanwhile.
        cv_.wait_for(lock, std::chrono::milliseconds(100));
        continue;
      }
      batch.swap(commands_);
    }
    for (auto& c : batch) {
      if (c.kind == Command::kCapture) {
        // A requested capture takes one time step: its images get a stamp of their own with a
        // transform published for it (a robot that restarted has none for older stamps).
        stepOnce();
        captureAndPublish(c.robot);
      } else {
        try {
          sim_->followPath(c.robot, c.path);
        } catch (const std::exception& e) {
          ROS_ERROR("simulator: %s: %s", io_[c.robot].ns.c_str(), e.what());
        }
        publishState(c.robot);
        recordFlown(c.robot, !sim_->robot(c.robot).moving);  // a teleport jump arrives at once
      }
    }
    bool moving = false;
    for (int i = 0; i < sim_->numRobots(); ++i) moving |= sim_->robot(i).moving;
    if (!moving) continue;
    stepOnce();
  }
}

void SimulatorRos::stepOnce() {
  const std::vector<int> arrived = sim_->step();
  publishClock();
  publishPoses();
  for (int i = 0; i < sim_->numRobots(); ++i) recordFlown(i, !sim_->robot(i).moving);
  for (int id : arrived) {
    if (cfg_.capture_on_arrival) captureAndPublish(id);
    else publishState(id);
  }
}

}  // namespace mapnbv_ros
