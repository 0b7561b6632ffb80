<?xml version="1.0"?>
<package format="2">
  <name>mapnbv_ros</name>
  <version>0.1.0</version>
  <description>ROS nodelets of MAP-NBV: simulator, depth segmentation, fusion; launch files.</description>
  <maintainer email="maintainers@users.noreply.example">MAP-NBV maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>message_filters</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>mapnbv_msgs</depend>
  <depend>mapnbv_core</depend>
  <depend>yaml-cpp</depend>
  <!-- rviz:=true in the launch files (scripts/rviz_launcher.py); optional: without it the
       launcher says so and the rest runs. -->
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
