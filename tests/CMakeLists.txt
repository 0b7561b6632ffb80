cmake_minimum_required(VERSION 3.10)
project(mapnbv_integration_tests)
set(CMAKE_CXX_STANDARD 17)
find_package(catkin REQUIRED)
catkin_package()
catkin_install_python(PROGRAMS scripts/check_mission.py scripts/check_pitched_mission.py scripts/check_comm_faults.py scripts/check_real_camera.py scripts/check_prediction.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(catkin REQUIRED COMPONENTS roscpp rostest sensor_msgs mapnbv_msgs mapnbv_core mapnbv_ros)
  include_directories(${catkin_INCLUDE_DIRS})
  # Each scenario folder: <name>/<name>.test, its config and meshes, and test_<name>.cc.
  foreach(scenario sensing_two_robots)
    add_rostest_gtest(test_${scenario} ${scenario}/${scenario}.test ${scenario}/test_${scenario}.cc)
    target_link_libraries(test_${scenario} ${catkin_LIBRARIES})
    add_dependencies(test_${scenario} ${catkin_EXPORTED_TARGETS})
  endforeach()
  # Scenarios checked by a Python node (scripts/check_*.py).
  foreach(scenario mission_two_robots mission_out_of_range mission_pitched_views comm_faults real_camera_interface prediction_lowers_cd)
    add_rostest(${scenario}/${scenario}.test)
  endforeach()
  add_rostest(real_camera_interface/real_camera_mask.test)
  # Command-line scenarios (their own master, no roslaunch): Python unittest via rosunit.
  foreach(scenario bad_inputs same_seed_twice ros_batch_agreement batch_evaluator rviz_config separate_hosts robot_restart
      robot_lost command_line adversary tf_stalled_listener slurm_array mission_monitor)
    catkin_run_tests_target(pyunit ${scenario} pyunit-${scenario}.xml
      COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${scenario}/test_${scenario}.py --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-${scenario}.xml"
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${scenario})
  endforeach()
endif()
