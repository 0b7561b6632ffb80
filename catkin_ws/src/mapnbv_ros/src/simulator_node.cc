// Simulator node: rosrun mapnbv_ros simulator_node _config_file:=<sim.yaml>
// Exits non-zero with a message naming the file or key on bad configuration.
#include <ros/ros.h>

#include "mapnbv_ros/simulator_ros.h"

int main(int argc, char** argv) {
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
