<?xml version="1.0"?>
<package format="2">
  <name>mapnbv_integration_tests</name>
  <version>0.1.0</version>
  <description>rostest integration scenarios of the MAP-NBV stack; one folder per scenario (test, launch, config).</description>
  <maintainer email="maintainers@users.noreply.example">MAP-NBV maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roscpp</test_depend>
  <test_depend>sensor_msgs</test_depend>
  <test_depend>mapnbv_msgs</test_depend>
  <test_depend>mapnbv_core</test_depend>
  <test_depend>mapnbv_ros</test_depend>
</package>
