cmake_minimum_required(VERSION 3.10)
project(scd_core)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The message and bag packages are for the build_octree CLI's bag reader only (scd_bag_reader
# below); nothing else in the package sees their headers or links them.
find_package(catkin REQUIRED COMPONENTS geometry_msgs rosbag_storage rostime sensor_msgs tf2 tf2_msgs)
find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

# The core's promise: another project can take it without ROS. Checked at configure time, so a
# ROS include in a public header fails the build, not a review.
file(GLOB_RECURSE SCD_CORE_HEADERS "${PROJECT_SOURCE_DIR}/include/*.h")
foreach(header ${SCD_CORE_HEADERS})
  file(STRINGS "${header}" ros_includes REGEX "#include [<\"](ros|rosbag|tf2[a-z_]*|[a-z_]+_msgs|dynamic_reconfigure|message_filters|xmlrpcpp)/")
  if(ros_includes)
    message(FATAL_ERROR "${header} includes ROS (${ros_includes}); scd_core headers must stay ROS-free")
  endif()
endforeach()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME} scd_builder
  DEPENDS OCTOMAP YAML_CPP
)

include_directories(include ${OCTOMAP_INCLUDE_DIRS})

# Comparison, clustering, regions, octree files.
add_library(${PROJECT_NAME}
  src/algorithm_fast.cpp
  src/algorithm_thesis.cpp
  src/bounding_box.cpp
  src/cell.cpp
  src/cell_export.cpp
  src/cluster_growth.cpp
  src/clusters.cpp
  src/compact_octree.cpp
  src/confined_path.cpp
  src/detection.cpp
  src/detection_config.cpp
  src/incidence.cpp
  src/incremental_detection.cpp
  src/octree_delta.cpp
  src/octree_io.cpp
  src/regions_io.cpp
  src/registration.cpp
  src/visibility.cpp
)
target_link_libraries(${PROJECT_NAME} ${OCTOMAP_LIBRARIES} ${YAML_CPP_LIBRARIES} Threads::Threads)

# The octree builder's core: integrator, depth -> points, searchable-space file, parameters.
add_library(scd_builder
  src/builder/box_clear.cpp
  src/builder/builder_params.cpp
  src/builder/changed_bounds.cpp
  src/builder/depth_to_points.cpp
  src/builder/fast_integrator.cpp
  src/builder/fast_integrator_depth.cpp
  src/builder/integrator_config.cpp
  src/builder/morton_update.cpp
  src/builder/organised_cloud.cpp
  src/builder/packed_cloud.cpp
  src/builder/parallel_update.cpp
  src/builder/projective_pass.cpp
  src/builder/searchable_space.cpp
  src/builder/thread_team.cpp
  src/builder/yaml_param_source.cpp
)
target_link_libraries(scd_builder ${PROJECT_NAME} ${OCTOMAP_LIBRARIES} ${YAML_CPP_LIBRARIES} Threads::Threads)

# Offline CLI: rosrun scd_core detect --model M.bt --target T.bt --json out.json
add_executable(scd_detect
  src/cli/cli_options.cpp
  src/cli/detect_app.cpp
  src/cli/detect_main.cpp
  src/cli/result_json.cpp
)
set_target_properties(scd_detect PROPERTIES OUTPUT_NAME detect)
target_link_libraries(scd_detect ${PROJECT_NAME})

# The bag reader, the only ROS-touching code of the package (rosbag_storage and message headers,
# no roscpp), private to the CLI: rosrun scd_core build_octree --bag X.bag --out X.ot
add_library(scd_bag_reader STATIC src/cli/bag_integration.cpp)
target_include_directories(scd_bag_reader SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(scd_bag_reader scd_builder ${catkin_LIBRARIES})
add_executable(scd_build_octree src/cli/build_octree_main.cpp)
set_target_properties(scd_build_octree PROPERTIES OUTPUT_NAME build_octree)
target_link_libraries(scd_build_octree scd_bag_reader)

# Benchmarks (bench/run_detector.sh, bench/run_builder.sh, bench/builder/carve_stop.sh at the
# workspace root) and the built-tree check against scenario_sim's truth (the pipeline rostest).
add_executable(scd_bench_scenes bench/detector/make_scenes.cpp bench/detector/synthetic_scene.cpp)
target_link_libraries(scd_bench_scenes ${PROJECT_NAME})
add_executable(scd_bench_incremental bench/detector/incremental_cycle.cpp)
target_link_libraries(scd_bench_incremental scd_builder)
add_executable(bench_builder src/builder/bench/bench_builder.cpp src/builder/bench/builder_cases.cpp
  src/builder/bench/pcd_xyz.cpp src/builder/bench/projective_cases.cpp src/builder/bench/synthetic_rack.cpp src/builder/bench/tree_agreement.cpp)
target_link_libraries(bench_builder scd_builder)
add_executable(octree_flips src/builder/bench/octree_flips.cpp)
target_link_libraries(octree_flips ${OCTOMAP_LIBRARIES})
add_executable(octree_truth_iou src/builder/truth_iou_main.cpp)
target_link_libraries(octree_truth_iou ${OCTOMAP_LIBRARIES} ${YAML_CPP_LIBRARIES})

install(TARGETS bench_builder octree_flips octree_truth_iou scd_bench_incremental scd_bench_scenes scd_build_octree scd_builder ${PROJECT_NAME} scd_detect
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  # Debian's catkin links gtest without its main(); our tests use the stock one.
  function(core_add_gtest name)
    catkin_add_gtest(${name} ${ARGN})
    target_link_libraries(${name} GTest::gtest_main)
  endfunction()

  core_add_gtest(scd_test_core
    test/test_cluster_growth.cpp
    test/test_compact_octree.cpp
    test/test_confined_path.cpp
    test/test_octree_write_faults.cpp
    test/test_core_io.cpp
    test/test_detection_octree.cpp
    test/test_detection_regions.cpp
    test/test_extent_growth.cpp
    test/test_fast_vs_thesis.cpp
    test/test_firm_free.cpp
    test/test_growth_lookups.cpp
    test/test_incidence.cpp
    test/test_region_extent_centre.cpp
    test/test_registration_and_centre.cpp
    test/test_robustness.cpp
    test/test_visibility.cpp
  )
  target_link_libraries(scd_test_core ${PROJECT_NAME})

  # PCL's own readers check that the exported PLY/PCD files are what viewers read.
  find_package(PCL REQUIRED COMPONENTS common io)
  core_add_gtest(scd_test_cell_export test/test_cell_export.cpp)
  target_include_directories(scd_test_cell_export SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(scd_test_cell_export ${PROJECT_NAME} ${PCL_LIBRARIES})

  core_add_gtest(scd_test_builder_core
    test/builder/test_box_clear.cpp
    test/builder/test_builder_inputs.cpp
    test/builder/test_changed_bounds.cpp
    test/builder/test_fast_integrator.cpp
    test/builder/test_integrator_changes.cpp
    test/builder/test_morton_update.cpp
    test/builder/test_organised_cloud.cpp
    test/builder/test_packed_cloud.cpp
    test/builder/test_parallel_update.cpp
    test/builder/test_pose_jump_gate.cpp
    test/builder/test_projective_integration.cpp
  )
  target_compile_definitions(scd_test_builder_core PRIVATE
    SCD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/../../config")
  target_link_libraries(scd_test_builder_core scd_builder)

  # Incremental cycles against the full comparison, with the builder's changed boxes.
  core_add_gtest(scd_test_incremental test/test_incremental_detection.cpp)
  target_link_libraries(scd_test_incremental scd_builder)

  # Deltas applied in turn give the sender's tree; the test makes its trees with the integrator.
  core_add_gtest(scd_test_octree_delta test/test_octree_delta.cpp)
  target_link_libraries(scd_test_octree_delta scd_builder)

  core_add_gtest(scd_test_result_json test/cli/test_result_json.cpp src/cli/result_json.cpp)
  target_include_directories(scd_test_result_json PRIVATE src/cli)
  target_link_libraries(scd_test_result_json ${PROJECT_NAME})

  # build_octree's bag reader on bags the test writes with rosbag_storage.
  core_add_gtest(scd_test_bag_reader test/cli/test_bag_integration.cpp)
  target_include_directories(scd_test_bag_reader PRIVATE src/cli)
  target_include_directories(scd_test_bag_reader SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(scd_test_bag_reader scd_bag_reader ${catkin_LIBRARIES})
endif()
