cmake_minimum_required(VERSION 3.10)
project(mapnbv_core)

# ROS-free core: builds as a catkin package inside the workspace, or standalone with plain CMake
# (cmake -S catkin_ws/src/mapnbv_core -B build) for the batch tools and quick gtest runs.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Inside a catkin workspace the top level defines CATKIN_DEVEL_PREFIX; standalone builds skip catkin.
if(DEFINED CATKIN_DEVEL_PREFIX)
  find_package(catkin REQUIRED)
endif()
find_package(Eigen3 REQUIRED)
find_package(octomap REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
find_package(ompl REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core dnn)
find_library(QHULL_R_LIBRARY NAMES qhull_r REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)

set(CORE_SOURCES
  src/common/config_reader.cc
  src/common/transforms.cc
  src/sim/mesh.cc
  src/sim/mesh_io.cc
  src/sim/ray_caster.cc
  src/sim/surface_sampling.cc
  src/sim/scene.cc
  src/sim/surface_distance.cc
  src/sim/simulator.cc
  src/sensing/camera_model.cc
  src/sensing/depth_segmentation.cc
  src/mapping/voxel_cloud.cc
  src/mapping/scene_occupancy.cc
  src/mapping/point_cloud_io.cc
  src/mapping/observation_fusion.cc
  src/planning/candidate_views.cc
  src/planning/continuation.cc
  src/planning/communication_graph.cc
  src/planning/subgraph_membership.cc
  src/planning/visibility.cc
  src/planning/surfel_visibility.cc
  src/planning/path_planner.cc
  src/planning/nbv_planner.cc
  src/planning/view_assignment.cc
  src/planning/frontier.cc
  src/planning/strategies/team_strategy.cc
  src/planning/strategies/sequential_greedy.cc
  src/planning/strategies/centralized_optimal.cc
  src/planning/strategies/frontier_baseline.cc
  src/planning/strategies/random_views.cc
  src/metrics/reconstruction_metrics.cc
  src/evaluation/mission_runner.cc
  src/evaluation/mission_trace.cc
  src/evaluation/object_manifest.cc
  src/completion/normalization.cc
  src/completion/point_sampling.cc
  src/completion/npy_io.cc
  src/completion/predictor.cc
  src/completion/network_predictor.cc
  src/completion/prediction_filter.cc
  src/completion/partial_views.cc
  src/security/team_auth.cc
)

if(catkin_FOUND)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES mapnbv_core
    DEPENDS OCTOMAP EIGEN3
  )
  set(CORE_BIN_DIR ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
else()
  set(CORE_BIN_DIR ${CMAKE_BINARY_DIR})
endif()

add_library(mapnbv_core SHARED ${CORE_SOURCES})
target_include_directories(mapnbv_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  ${EIGEN3_INCLUDE_DIR} ${OCTOMAP_INCLUDE_DIRS})
target_include_directories(mapnbv_core PRIVATE ${OMPL_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(mapnbv_core PUBLIC ${OCTOMAP_LIBRARIES} yaml-cpp OpenMP::OpenMP_CXX Threads::Threads
  PRIVATE embree assimp OpenSSL::Crypto ${OMPL_LIBRARIES} ${QHULL_R_LIBRARY} opencv_core opencv_dnn)
target_compile_options(mapnbv_core PRIVATE -Wall -Wextra -Wno-unused-parameter)

# Command-line tools (ROS-free): benchmarks and the mesh/partial-cloud utilities.
foreach(tool benchmark_sensing benchmark_planning benchmark_completion mesh_info make_completion_data run_mission evaluate
    benchmark_assignment view_space_ceiling evaluate_completion team_key)
  add_executable(mapnbv_${tool} tools/${tool}.cc)
  target_link_libraries(mapnbv_${tool} mapnbv_core)
  set_target_properties(mapnbv_${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CORE_BIN_DIR})
endforeach()
target_sources(mapnbv_evaluate PRIVATE tools/evaluate_job.cc tools/evaluate_slurm.cc)
foreach(tool run_mission evaluate view_space_ceiling evaluate_completion)
  target_compile_definitions(mapnbv_${tool} PRIVATE
    MAPNBV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../config"
    MAPNBV_DEFAULT_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/../../../models_onnx/completion.onnx")
endforeach()
target_compile_definitions(mapnbv_benchmark_completion PRIVATE
  MAPNBV_DEFAULT_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/../../../models_onnx/completion.onnx")
target_compile_definitions(mapnbv_benchmark_assignment PRIVATE
  MAPNBV_DEFAULT_MESH="${CMAKE_CURRENT_SOURCE_DIR}/../mapnbv_objects/meshes/default_airplane.obj")
target_compile_definitions(mapnbv_benchmark_planning PRIVATE
  MAPNBV_DEFAULT_MESH="${CMAKE_CURRENT_SOURCE_DIR}/../mapnbv_objects/meshes/default_airplane.obj")

# gtests: one binary per area, test/test_<area>.cc
set(CORE_TESTS test_camera_model test_ray_caster test_voxel_cloud test_metrics test_scene_occupancy
  test_config test_mesh_io test_simulator test_planning test_completion test_network_predictor test_mission_runner
  test_view_assignment test_frontier test_view_spaces test_partial_views test_team_auth test_communication
  test_visibility test_continuation)
if(catkin_FOUND)
  if(CATKIN_ENABLE_TESTING)
    foreach(t ${CORE_TESTS})
      catkin_add_gtest(${t} test/${t}.cc WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/test)
      target_link_libraries(${t} mapnbv_core gtest_main)
      target_compile_definitions(${t} PRIVATE MAPNBV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
        MAPNBV_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../models_onnx"
        MAPNBV_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../config")
    endforeach()
  endif()
else()
  find_package(GTest REQUIRED)
  enable_testing()
  foreach(t ${CORE_TESTS})
    add_executable(${t} test/${t}.cc)
    target_link_libraries(${t} mapnbv_core GTest::gtest GTest::gtest_main)
    target_compile_definitions(${t} PRIVATE MAPNBV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
      MAPNBV_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../models_onnx")
    add_test(NAME ${t} COMMAND ${t})
  endforeach()
endif()

if(catkin_FOUND)
  install(TARGETS mapnbv_core LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
endif()
