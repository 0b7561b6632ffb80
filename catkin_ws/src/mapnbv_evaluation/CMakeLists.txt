cmake_minimum_required(VERSION 3.10)
project(mapnbv_evaluation)

# Pure Python package: make_report.py turns a benchmark results folder (rounds.csv, runs.csv,
# optional experiment.yaml, written by the C++ batch evaluator) into REPORT.md plus figures/.
# make_report.py is the command line; the work is in the Python package scripts/report/, which
# the script imports from its own (real) directory.
find_package(catkin REQUIRED)
catkin_package()

catkin_install_python(PROGRAMS
  scripts/make_report.py
  scripts/plot_scale.py
  scripts/merge_tables.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# Installed beside the script (the devel-space relay runs the source file, which finds
# scripts/report/ next to it).
install(DIRECTORY scripts/report
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  FILES_MATCHING PATTERN "*.py"
  PATTERN "__pycache__" EXCLUDE)

if(CATKIN_ENABLE_TESTING)
  # Plain unittest suite (numpy + matplotlib, no nose / pytest needed); it writes its own JUnit XML.
  find_program(MAPNBV_EVALUATION_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT MAPNBV_EVALUATION_PYTHON3)
    set(MAPNBV_EVALUATION_PYTHON3 /usr/bin/python3)
  endif()
  catkin_run_tests_target(pyunit test_make_report pyunit-test_make_report.xml
    COMMAND "${MAPNBV_EVALUATION_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_make_report.py --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-test_make_report.xml"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  catkin_run_tests_target(pyunit test_report_statistics pyunit-test_report_statistics.xml
    COMMAND "${MAPNBV_EVALUATION_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_report_statistics.py --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-test_report_statistics.xml"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  catkin_run_tests_target(pyunit test_plot_scale pyunit-test_plot_scale.xml
    COMMAND "${MAPNBV_EVALUATION_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_plot_scale.py --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-test_plot_scale.xml"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  catkin_run_tests_target(pyunit test_merge_tables pyunit-test_merge_tables.xml
    COMMAND "${MAPNBV_EVALUATION_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test/test_merge_tables.py --xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-test_merge_tables.xml"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endif()
