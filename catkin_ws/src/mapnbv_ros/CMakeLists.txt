cmake_minimum_required(VERSION 3.10)
project(mapnbv_ros)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS roscpp nodelet pluginlib message_filters tf2_ros tf2_msgs sensor_msgs geometry_msgs
  nav_msgs std_msgs rosgraph_msgs visualization_msgs mapnbv_msgs mapnbv_core)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES mapnbv_ros
  CATKIN_DEPENDS roscpp nodelet message_filters tf2_ros tf2_msgs sensor_msgs geometry_msgs nav_msgs visualization_msgs mapnbv_msgs
    mapnbv_core
)

include_directories(include ${catkin_INCLUDE_DIRS})

# Thin ROS layer: parameter mapping, message conversions, the simulator front end, rviz markers.
add_library(mapnbv_ros src/ros_params.cc src/conversions.cc src/simulator_ros.cc src/visualization.cc
  src/robot_state_store.cc src/tf_listener.cc src/planner_messages.cc src/callback_thread.cc)
target_link_libraries(mapnbv_ros ${catkin_LIBRARIES} yaml-cpp)
add_dependencies(mapnbv_ros ${catkin_EXPORTED_TARGETS})

add_library(mapnbv_ros_nodelets src/simulator_nodelet.cc src/depth_segmentation_nodelet.cc src/fusion_nodelet.cc
  src/prediction_nodelet.cc src/planner_nodelet.cc src/robot_interface_nodelet.cc)
target_link_libraries(mapnbv_ros_nodelets mapnbv_ros ${catkin_LIBRARIES})
add_dependencies(mapnbv_ros_nodelets ${catkin_EXPORTED_TARGETS})

add_executable(simulator_node src/simulator_node.cc)
target_link_libraries(simulator_node mapnbv_ros ${catkin_LIBRARIES})

add_executable(planner_node src/planner_node.cc)
target_link_libraries(planner_node mapnbv_ros ${catkin_LIBRARIES})

add_executable(mission_monitor src/mission_monitor_node.cc)
target_link_libraries(mission_monitor mapnbv_ros ${catkin_LIBRARIES})

add_executable(communication_relay src/communication_relay_node.cc)
target_link_libraries(communication_relay mapnbv_ros ${catkin_LIBRARIES})

# A hostile radio peer (forged, replayed and flooded team messages) for tests/adversary.
add_executable(team_adversary src/team_adversary_node.cc)
add_dependencies(team_adversary ${catkin_EXPORTED_TARGETS})
target_link_libraries(team_adversary mapnbv_ros ${catkin_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_conversions test/test_conversions.cc)
  target_link_libraries(test_conversions mapnbv_ros ${catkin_LIBRARIES} gtest_main)
  catkin_add_gtest(test_planner_messages test/test_planner_messages.cc)
  target_link_libraries(test_planner_messages mapnbv_ros ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_planner_messages ${catkin_EXPORTED_TARGETS})
  catkin_add_gtest(test_robot_state_store test/test_robot_state_store.cc)
  target_link_libraries(test_robot_state_store mapnbv_ros ${catkin_LIBRARIES} gtest_main)
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_fuzz_nodelets test/fuzz_nodelets.test test/test_fuzz_nodelets.cc)
  target_link_libraries(test_fuzz_nodelets mapnbv_ros ${catkin_LIBRARIES})
  add_dependencies(test_fuzz_nodelets mapnbv_ros_nodelets)
  # A burst of transforms far beyond tf2_ros's queue of 100 is kept whole.
  add_rostest_gtest(test_tf_listener test/tf_listener.test test/test_tf_listener.cc)
  target_link_libraries(test_tf_listener mapnbv_ros ${catkin_LIBRARIES})
  catkin_add_gtest(test_team_auth_ros test/test_team_auth_ros.cc)
  target_link_libraries(test_team_auth_ros mapnbv_ros ${catkin_LIBRARIES} gtest_main)
  add_dependencies(test_team_auth_ros ${catkin_EXPORTED_TARGETS})
  catkin_add_gtest(test_visualization test/test_visualization.cc)
  target_link_libraries(test_visualization mapnbv_ros ${catkin_LIBRARIES} gtest_main)
endif()

install(TARGETS mapnbv_ros mapnbv_ros_nodelets simulator_node planner_node mission_monitor communication_relay team_adversary
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# rviz: the configuration generator and the launcher (rviz:=true in the launch files).
catkin_install_python(PROGRAMS scripts/make_rviz_config.py scripts/rviz_launcher.py scripts/rviz_screenshot.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
