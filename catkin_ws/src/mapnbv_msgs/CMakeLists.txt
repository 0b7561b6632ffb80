cmake_minimum_required(VERSION 3.10)
project(mapnbv_msgs)
find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs sensor_msgs)
add_message_files(FILES Observation.msg OctomapBinary.msg RobotState.msg FusionStatus.msg TargetInfo.msg
  Claim.msg Beacon.msg PlannerStatus.msg ObservationDigest.msg Auth.msg InboxCounts.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs sensor_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs sensor_msgs)
