<?xml version="1.0"?>
<package format="2">
  <name>mapnbv_core</name>
  <version>0.1.0</version>
  <description>ROS-free core of MAP-NBV: mesh depth simulation, depth segmentation, fusion, OctoMap, metrics.</description>
  <maintainer email="maintainers@users.noreply.example">MAP-NBV maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>octomap</depend>
  <depend>yaml-cpp</depend>
  <depend>openssl</depend>
  <build_depend>assimp</build_depend>
  <build_depend>embree</build_depend>
  <test_depend>gtest</test_depend>
</package>
