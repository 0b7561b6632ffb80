#pragma once
// Multi-robot depth-camera simulator on simulated time (no wall-clock anywhere): the same class
// serves the ROS simulator nodelet and the batch evaluator, so both see identical captures.
//
// Motion modes (paper Section V-A): `teleport` is the ShapeNet setup (free-floating, yaw-only
// cameras that jump to a view); `fly` follows a path at a set speed (AirSim setup), accumulating
// distance flown, and the robot captures when it arrives.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "mapnbv/sensing/camera_model.h"
#include "mapnbv/sim/scene.h"

namespace mapnbv {

struct RobotStart {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;  // rad
};

struct SimulatorConfig {
  SceneConfig scene;
  CameraConfig camera;
  std::string motion_mode = "teleport";  // teleport | fly
  double speed = 2.0;      // m/s in fly mode
  double time_step = 0.05; // s of simulated time per step
  int num_robots = 2;
  std::vector<RobotStart> initial_poses;  // explicit poses; if empty, random start below
  // Random start (paper: robots start close together at a random spot looking at the object):
  double start_distance_factor = 1.5;  // * half the target's largest horizontal extent + margin
  // > 0: instead, on the start azimuth's ray where it is this many metres (horizontally) from
  // the target's bounding box (a large object: the team starts within its cameras' range).
  double start_standoff = 0.0;
  // "box": start_standoff from the bounding box (horizontally); "surface": from the nearest point
  // of the target's footprint (its surface seen from above), so that a camera of that range sees
  // it even where the box's corner is empty, and at a height (start_height_factor's, moved where
  // needed) where that point is in the camera's vertical field of view.
  std::string start_standoff_from = "box";
  double start_height_factor = 0.5;    // * target height above its base
  double start_spacing = 1.0;          // metres between neighbouring robots
  // No random start inside an obstacle or within this many metres of one: the team turns from the
  // drawn azimuth to the nearest clear one (0: no check).
  double start_clearance = 1.0;
  // Camera mount: pitch of the camera below the horizon (rad), fixed for the paper's yaw-only setup.
  double camera_pitch = 0.0;
  int render_threads = 0;
  std::uint64_t seed = 1;

  // Parses the simulator YAML (scene, camera, robots, motion, ground_truth, seed). Unknown keys,
  // wrong types and bad values are InputErrors naming the key.
  static SimulatorConfig fromFile(const std::string& path);
  static SimulatorConfig fromConfig(ConfigReader& reader);
};

struct Waypoint {
  Eigen::Vector3d position;
  double yaw;
  double pitch = 0.0;  // rad, gimbal (> 0 looks down); the camera takes it on arrival at the waypoint
};

struct Capture {
  int robot_id = 0;
  std::uint64_t sequence = 0;    // per robot
  double stamp = 0.0;            // simulated seconds
  Transform T_world_base;        // robot pose
  Transform T_world_camera;      // optical frame
  DepthImage depth;
  LabelImage labels;
  bool inside_geometry = false;  // camera inside a mesh: empty capture (all NaN)
};

struct RobotStatus {
  Transform pose = Transform::Identity();
  double distance_flown = 0.0;
  bool moving = false;
  double gimbal_pitch = 0.0;  // rad, added to the camera mount's pitch (pitched view spaces)
  std::uint64_t captures = 0;
  std::uint64_t collisions = 0;  // flight segments that crossed geometry
};

class Simulator {
 public:
  explicit Simulator(const SimulatorConfig& config);

  const SimulatorConfig& config() const { return config_; }
  const Scene& scene() const { return *scene_; }
  const CameraModel& camera() const { return camera_; }
  int numRobots() const { return static_cast<int>(robots_.size()); }
  double time() const { return time_; }
  const RobotStatus& robot(int id) const;
  // Fixed camera mount relative to base_link.
  const Transform& baseToCamera() const { return T_base_camera_; }

  // teleport: jump there now. fly: straight-line path from the current pose.
  void goToView(int id, const Waypoint& view);
  // fly: follow the waypoints in order; teleport: jump to the last one.
  void followPath(int id, const std::vector<Waypoint>& path);
  // Advance simulated time by one time_step; returns the robots that arrived at their goal.
  std::vector<int> step();
  // Render robot `id`'s depth camera at its current pose.
  Capture capture(int id);

 private:
  struct Motion {
    std::vector<Waypoint> path;
    std::size_t next = 0;
  };
  void checkId(int id) const;
  // Not inside any geometry, and no obstacle within `clearance` metres of p.
  bool startIsClear(const Eigen::Vector3d& p, double clearance) const;

  SimulatorConfig config_;
  std::unique_ptr<Scene> scene_;
  CameraModel camera_;
  Transform T_base_camera_;
  std::vector<RobotStatus> robots_;
  std::vector<Motion> motions_;
  std::vector<std::mt19937_64> noise_rngs_;
  double time_ = 0.0;
};

}  // namespace mapnbv
