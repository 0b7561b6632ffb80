cmake_minimum_required(VERSION 3.10)
project(mapnbv_objects)

# Pure data / Python package: procedural test objects (generate_objects.py and its modules
# in scripts/procedural/), the default mesh (meshes/default_airplane.obj) and the FlightGear
# AC3D fetcher (fetch_flightgear.py).
find_package(catkin REQUIRED)
catkin_package()

catkin_install_python(PROGRAMS
  scripts/generate_objects.py
  scripts/fetch_flightgear.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# generate_objects.py imports its modules from procedural/ next to its real path.
install(DIRECTORY scripts/procedural
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  FILES_MATCHING PATTERN "*.py")

install(DIRECTORY meshes
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Plain unittest suite (numpy only, no nose / pytest needed); it writes its own JUnit XML.
  find_program(MAPNBV_OBJECTS_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT MAPNBV_OBJECTS_PYTHON3)
    set(MAPNBV_OBJECTS_PYTHON3 /usr/bin/python3)
  endif()
  catkin_run_tests_target(pyunit test_generate_objects pyunit-test_generate_objects.xml
    COMMAND "${MAPNBV_OBJECTS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_generate_objects.py --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-test_generate_objects.xml"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  catkin_run_tests_target(pyunit test_fetch_flightgear pyunit-test_fetch_flightgear.xml
    COMMAND "${MAPNBV_OBJECTS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_fetch_flightgear.py --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-test_fetch_flightgear.xml"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endif()
