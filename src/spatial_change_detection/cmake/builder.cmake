# Targets of the octree builder part (octree_builder_node, build_octree CLI, tests, bench).
find_package(Threads REQUIRED)

# ROS-free core: integrator, depth -> points, searchable-space file, parameters, octree files.
add_library(scd_builder
  src/builder/box_clear.cpp
  src/builder/builder_params.cpp
  src/builder/depth_to_points.cpp
  src/builder/fast_integrator.cpp
  src/builder/integrator_config.cpp
  src/builder/morton_update.cpp
  src/builder/searchable_space.cpp
  src/builder/yaml_param_source.cpp
)
target_link_libraries(scd_builder scd_core ${OCTOMAP_LIBRARIES} ${YAML_CPP_LIBRARIES} Threads::Threads)

install(TARGETS scd_builder
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(scd_test_builder_core
    test/builder/test_box_clear.cpp
    test/builder/test_fast_integrator.cpp
    test/builder/test_integrator_changes.cpp
    test/builder/test_builder_inputs.cpp
    test/builder/test_morton_update.cpp
  )
  target_compile_definitions(scd_test_builder_core PRIVATE
    SCD_CONFIG_DIR="${PROJECT_SOURCE_DIR}/../../config")
  target_link_libraries(scd_test_builder_core scd_builder ${GTEST_MAIN_LIBRARIES})
endif()

# Benchmark (bench/run_builder.sh): synthetic rack frames, ours vs liboctomap's insertPointCloud.
add_executable(bench_builder src/builder/bench/bench_builder.cpp src/builder/bench/synthetic_rack.cpp)
target_link_libraries(bench_builder scd_builder)
# Occupied-vs-free disagreement of two octrees of one scene (bench/builder/carve_stop.sh).
add_executable(octree_flips src/builder/bench/octree_flips.cpp)
target_link_libraries(octree_flips ${OCTOMAP_LIBRARIES})

# ROS glue: PointCloud2 conversions and the node class (topics, tf filter, services, reconfigure).
add_library(scd_builder_ros
  src/builder/changed_cells_cloud.cpp
  src/builder/cloud_conversion.cpp
  src/builder/occupancy_markers.cpp
  src/builder/octree_builder.cpp
)
add_dependencies(scd_builder_ros ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
target_link_libraries(scd_builder_ros scd_builder scd_ros_conversions ${catkin_LIBRARIES})

add_executable(octree_builder_node src/builder/octree_builder_node.cpp)
target_link_libraries(octree_builder_node scd_builder_ros)

# Offline CLI: bag -> octree file, reading depth/clouds and tf with the rosbag C++ API.
add_executable(build_octree src/builder/bag_integration.cpp src/builder/build_octree_main.cpp)
target_link_libraries(build_octree scd_builder_ros)

# Ground-truth check of a built tree against scenario_sim's truth YAML (used by the pipeline test).
add_executable(octree_truth_iou src/builder/truth_iou_main.cpp)
target_link_libraries(octree_truth_iou ${OCTOMAP_LIBRARIES} ${YAML_CPP_LIBRARIES})

install(TARGETS bench_builder build_octree octree_builder_node octree_flips octree_truth_iou scd_builder_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  # rostest is found in detector.cmake (included first; catkin_lint flags a second find_package).
  add_rostest_gtest(scd_rostest_octree_builder_node test/builder/octree_builder_node.test
    test/builder/octree_builder_node_rostest.cpp)
  target_link_libraries(scd_rostest_octree_builder_node scd_ros_conversions ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
endif()

if(CATKIN_ENABLE_TESTING)
  # Needs scenario_sim (make_scenario) and launch/playback.launch; run by rostest / run_tests.
  add_rostest(test/builder/pipeline.test DEPENDENCIES octree_builder_node octree_truth_iou)
  # octomap_server's interface, called as octomap_msgs clients do (GetOctomap, clear_bbx, reconfigure).
  add_rostest(test/builder/octree_builder_services.test DEPENDENCIES octree_builder_node)
endif()
