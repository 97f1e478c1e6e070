# Targets of the detector part (core library, detector_node, detect CLI, tests, bench).

# ROS-free core: octree I/O, comparison, clustering, regions (no ros/ includes, no catkin libs).
add_library(scd_core
  src/algorithm_fast.cpp
  src/algorithm_thesis.cpp
  src/bounding_box.cpp
  src/cell.cpp
  src/cell_export.cpp
  src/clusters.cpp
  src/detection.cpp
  src/detection_config.cpp
  src/octree_io.cpp
  src/regions_io.cpp
  src/registration.cpp
  src/visibility.cpp
)
target_link_libraries(scd_core ${OCTOMAP_LIBRARIES} ${YAML_CPP_LIBRARIES})

# octomap_compat_msgs::Octomap <-> liboctomap trees (used by the detector and the octree builder).
add_library(scd_ros_conversions src/octomap_conversions.cpp)
add_dependencies(scd_ros_conversions ${catkin_EXPORTED_TARGETS})
target_link_libraries(scd_ros_conversions scd_core ${catkin_LIBRARIES} ${OCTOMAP_LIBRARIES})

# Offline CLI: rosrun spatial_change_detection detect --model M.bt --target T.bt --json out.json
add_executable(scd_detect
  src/cli/cli_options.cpp
  src/cli/detect_app.cpp
  src/cli/detect_main.cpp
  src/cli/result_json.cpp
)
set_target_properties(scd_detect PROPERTIES OUTPUT_NAME detect)
target_link_libraries(scd_detect scd_core)

# The node: mode:=octree|regions, see README.
add_executable(detector_node
  src/node/cells_cloud.cpp
  src/node/detector_main.cpp
  src/node/detector_node.cpp
  src/node/outputs.cpp
  src/node/ros_params.cpp
)
add_dependencies(detector_node ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS} ${${PROJECT_NAME}_EXPORTED_TARGETS})
target_link_libraries(detector_node scd_ros_conversions scd_core ${catkin_LIBRARIES})

# Benchmark scene generator (bench/run_detector.sh at the workspace root runs it).
add_executable(scd_bench_scenes bench/detector/make_scenes.cpp bench/detector/synthetic_scene.cpp)
target_link_libraries(scd_bench_scenes scd_core)

install(TARGETS detector_node scd_bench_scenes scd_core scd_detect scd_ros_conversions
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  # Debian's catkin links gtest without its main(); our tests use the stock one.
  function(scd_add_gtest name)
    catkin_add_gtest(${name} ${ARGN})
    target_link_libraries(${name} GTest::gtest_main)
  endfunction()

  scd_add_gtest(scd_test_octomap_conversions test/test_octomap_conversions.cpp)
  target_link_libraries(scd_test_octomap_conversions scd_ros_conversions)

  scd_add_gtest(scd_test_core
    test/test_core_io.cpp
    test/test_detection_octree.cpp
    test/test_detection_regions.cpp
    test/test_fast_vs_thesis.cpp
    test/test_registration_and_centre.cpp
    test/test_robustness.cpp
    test/test_visibility.cpp
  )
  target_link_libraries(scd_test_core scd_core)

  # PCL's own readers check that the exported PLY/PCD files are what viewers read.
  find_package(PCL REQUIRED COMPONENTS common io)
  scd_add_gtest(scd_test_cell_export test/test_cell_export.cpp)
  target_include_directories(scd_test_cell_export SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(scd_test_cell_export scd_core ${PCL_LIBRARIES})

  find_package(rostest REQUIRED)
  add_rostest(test/detector_octree.test DEPENDENCIES detector_node)
  add_rostest(test/detector_regions.test DEPENDENCIES detector_node)
  add_rostest(test/detector_searchable_params.test DEPENDENCIES detector_node)
  add_rostest(test/detector_cells_cloud.test DEPENDENCIES detector_node)
endif()
