<?xml version="1.0"?>
<package format="2">
  <name>mapnbv_msgs</name>
  <version>0.1.0</version>
  <description>Messages of the MAP-NBV stack: shared observations, OctoMap, robot and fusion state.</description>
  <maintainer email="maintainers@users.noreply.example">MAP-NBV maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
</package>
