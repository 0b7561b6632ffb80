<?xml version="1.0"?>
<package format="2">
  <name>mapnbv_objects</name>
  <version>0.1.0</version>
  <description>
    Test objects for MAP-NBV: a procedural generator of closed triangle meshes in five classes
    (airplane, rocket, tower, train, watercraft), a small default airplane mesh, and a fetcher
    that copies (and cleans) real AC3D models from the Debian FlightGear data packages
    flightgear-data-ai / flightgear-data-models into a git-ignored data folder.
  </description>
  <maintainer email="maintainers@users.noreply.example">MAP-NBV maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <test_depend>python3-numpy</test_depend>
</package>
