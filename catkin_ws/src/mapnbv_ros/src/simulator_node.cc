// Simulator node: rosrun mapnbv_ros simulator_node _config_file:=<sim.yaml>
// Exits non-zero with a message naming the file or key on bad configuration.
#include "mapnbv_ros/ros_params.h"
#include <ros/ros.h>

#include "mapnbv_ros/simulator_ros.h"

namespace {
const char* kUsage =
    "usage: rosrun mapnbv_ros simulator_node [ROS remaps] (parameters: ~scene (config/default_scene.yaml\n"
    "  keys), ~num_robots, ~motion_mode, ~seed, ~flown_path_spacing)\n"
    "The multi-robot depth-camera simulator.\n";
}  // namespace

int main(int argc, char** argv) {
  mapnbv_ros::handleNodeCommandLine(argc, argv, kUsage);
  ros::init(argc, argv, "simulator");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<mapnbv_ros::SimulatorRos> sim;
  try {
    sim = std::make_unique<mapnbv_ros::SimulatorRos>(nh, pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("simulator: %s", e.what());
    return 1;
  }
  sim->start();
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
