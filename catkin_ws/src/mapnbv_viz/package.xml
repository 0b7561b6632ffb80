<?xml version="1.0"?>
<package format="2">
  <name>mapnbv_viz</name>
  <version>0.1.0</version>
  <description>
    ROS-free offline renderer for MAP-NBV: draws point clouds, line strips and arrows with OSMesa
    (software OpenGL, no display) into PNG images, and mapnbv_render_trace, which renders a saved
    mission trace: per-round observations, predictions, candidate and chosen views (paper Fig. 1)
    and top-down flight paths (Fig. 5).
  </description>
  <maintainer email="maintainers@users.noreply.example">MAP-NBV maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>mapnbv_core</depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <!-- OSMesa (Debian libosmesa6-dev) has no rosdep key we can rely on: it is installed from
       launch_scripts/debian_packages.txt, and CMakeLists.txt stops with a clear message without it. -->
  <test_depend>gtest</test_depend>
</package>
