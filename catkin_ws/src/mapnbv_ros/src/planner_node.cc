// The MAP-NBV planner as a plain node (the nodelet loaded in-process), for
//   rosrun mapnbv_ros planner_node __ns:=robot_<i> _robot_id:=<i>
// with the parameters of config/planner.yaml in its private namespace.
#include "mapnbv_ros/ros_params.h"
#include <nodelet/loader.h>
#include <ros/ros.h>

namespace {
const char* kUsage =
    "usage: rosrun mapnbv_ros planner_node [ROS remaps] (parameters as the mapnbv_ros/Planner nodelet:\n"
    "  config/planner.yaml, plus ~robot_id)\n"
    "The MAP-NBV planner of one robot as a standalone node.\n";
}  // namespace

int main(int argc, char** argv) {
  mapnbv_ros::handleNodeCommandLine(argc, argv, kUsage);
  ros::init(argc, argv, "planner");
  nodelet::Loader loader;
  nodelet::M_string remap(ros::names::getRemappings());
  nodelet::V_string args(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), "mapnbv_ros/Planner", remap, args)) {
    ROS_FATAL("planner: could not load the mapnbv_ros/Planner nodelet (see the error above)");
    return 1;
  }
  ros::spin();
  return 0;
}
