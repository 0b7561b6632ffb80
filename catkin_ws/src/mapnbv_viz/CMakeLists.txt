cmake_minimum_required(VERSION 3.10)
project(mapnbv_viz)

# ROS-free offline renderer (OSMesa, legacy fixed-function OpenGL) for point clouds, line strips and
# arrows, plus the mission-trace viewer mapnbv_render_trace. Builds as a catkin package inside the
# workspace, or standalone with plain CMake:
#   cmake -S catkin_ws/src/mapnbv_viz -B /tmp/build_viz -DCMAKE_BUILD_TYPE=Release
#   cmake --build /tmp/build_viz -j1 && ctest --test-dir /tmp/build_viz --output-on-failure
# (standalone mode compiles mapnbv_core from ../mapnbv_core inside the same build).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(DEFINED CATKIN_DEVEL_PREFIX)
  find_package(catkin REQUIRED COMPONENTS mapnbv_core)
else()
  # Standalone: build mapnbv_core from the sibling folder. By default only the mapnbv_core library
  # (and whatever our targets need) is built, and its own tests are left out of this build's ctest;
  # -DMAPNBV_VIZ_WITH_CORE_TESTS=ON builds and registers all of mapnbv_core's tools and tests too.
  option(MAPNBV_VIZ_WITH_CORE_TESTS "Also build and run mapnbv_core's tools and tests" OFF)
  if(MAPNBV_VIZ_WITH_CORE_TESTS)
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../mapnbv_core ${CMAKE_BINARY_DIR}/mapnbv_core)
  else()
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../mapnbv_core ${CMAKE_BINARY_DIR}/mapnbv_core EXCLUDE_FROM_ALL)
  endif()
endif()

find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
# OSMesa exports the whole GL API itself: link libOSMesa only, never libGL (no X server, no GLX).
find_path(OSMESA_INCLUDE_DIR NAMES GL/osmesa.h)
find_library(OSMESA_LIBRARY NAMES OSMesa OSMesa32 OSMesa16)
if(NOT OSMESA_INCLUDE_DIR OR NOT OSMESA_LIBRARY)
  message(FATAL_ERROR "mapnbv_viz needs OSMesa (Debian: apt-get install libosmesa6-dev)")
endif()

if(catkin_FOUND)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES mapnbv_viz
    CATKIN_DEPENDS mapnbv_core
  )
  set(VIZ_BIN_DIR ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  set(VIZ_CORE_LIBRARIES ${catkin_LIBRARIES})
else()
  set(VIZ_BIN_DIR ${CMAKE_BINARY_DIR})
  set(VIZ_CORE_LIBRARIES mapnbv_core)
endif()

add_library(mapnbv_viz SHARED
  src/colours.cc
  src/offscreen_renderer.cc
  src/image_io.cc
  src/trace.cc
  src/trace_render.cc
)
target_include_directories(mapnbv_viz PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})
if(catkin_FOUND)
  target_include_directories(mapnbv_viz PUBLIC ${catkin_INCLUDE_DIRS})
endif()
target_include_directories(mapnbv_viz PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(mapnbv_viz PUBLIC ${VIZ_CORE_LIBRARIES} opencv_core opencv_imgcodecs opencv_imgproc
  PRIVATE yaml-cpp ${OSMESA_LIBRARY})
target_compile_options(mapnbv_viz PRIVATE -Wall -Wextra -Wno-unused-parameter)

add_executable(mapnbv_render_trace tools/render_trace.cc)
target_link_libraries(mapnbv_render_trace mapnbv_viz)
set_target_properties(mapnbv_render_trace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VIZ_BIN_DIR})
add_executable(mapnbv_render_clouds tools/render_clouds.cc)
target_link_libraries(mapnbv_render_clouds mapnbv_viz)
set_target_properties(mapnbv_render_clouds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${VIZ_BIN_DIR})

# gtests: test/test_<area>.cc (fast: small images, a synthetic trace written by the test itself)
set(VIZ_TESTS test_offscreen_renderer test_trace_render)
if(catkin_FOUND)
  if(CATKIN_ENABLE_TESTING)
    foreach(t ${VIZ_TESTS})
      catkin_add_gtest(${t} test/${t}.cc WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      target_link_libraries(${t} mapnbv_viz gtest_main)
    endforeach()
    target_compile_definitions(test_trace_render PRIVATE MAPNBV_RENDER_TRACE_BIN="$<TARGET_FILE:mapnbv_render_trace>"
      MAPNBV_RENDER_CLOUDS_BIN="$<TARGET_FILE:mapnbv_render_clouds>")
    add_dependencies(test_trace_render mapnbv_render_trace mapnbv_render_clouds)
  endif()
else()
  find_package(GTest REQUIRED)
  enable_testing()
  foreach(t ${VIZ_TESTS})
    add_executable(${t} test/${t}.cc)
    target_link_libraries(${t} mapnbv_viz GTest::gtest GTest::gtest_main)
    add_test(NAME ${t} COMMAND ${t} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endforeach()
  target_compile_definitions(test_trace_render PRIVATE MAPNBV_RENDER_TRACE_BIN="$<TARGET_FILE:mapnbv_render_trace>"
    MAPNBV_RENDER_CLOUDS_BIN="$<TARGET_FILE:mapnbv_render_clouds>")
  add_dependencies(test_trace_render mapnbv_render_trace mapnbv_render_clouds)
  if(NOT MAPNBV_VIZ_WITH_CORE_TESTS)
    # mapnbv_core's CMakeLists registers its gtests even though EXCLUDE_FROM_ALL leaves them unbuilt;
    # tell ctest to skip them so this build's ctest runs exactly the mapnbv_viz tests.
    get_property(core_tests DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../mapnbv_core PROPERTY TESTS)
    string(REPLACE ";" " " core_tests_str "${core_tests}")
    file(WRITE ${CMAKE_BINARY_DIR}/CTestCustom.cmake
      "# written by mapnbv_viz/CMakeLists.txt: mapnbv_core's tests are not built in this build\n"
      "list(APPEND CTEST_CUSTOM_TESTS_IGNORE ${core_tests_str})\n")
  endif()
endif()

if(catkin_FOUND)
  install(TARGETS mapnbv_viz LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(TARGETS mapnbv_render_trace mapnbv_render_clouds RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
  install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
endif()
