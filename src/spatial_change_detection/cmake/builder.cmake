# Targets of the octree builder part (octree_builder_node, tests). The ROS-free integrator and
# the bag-reading build_octree CLI are scd_core's.

# ROS glue: PointCloud2 conversions and the node class (topics, tf filter, services, reconfigure).
add_library(scd_builder_ros
  src/builder/builder_diagnostics.cpp
  src/builder/changed_cells_cloud.cpp
  src/builder/cloud_conversion.cpp
  src/builder/occupancy_markers.cpp
  src/builder/octree_builder.cpp
)
add_dependencies(scd_builder_ros ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})
target_link_libraries(scd_builder_ros scd_ros_conversions ${catkin_LIBRARIES})

add_executable(octree_builder_node src/builder/octree_builder_node.cpp)
target_link_libraries(octree_builder_node scd_builder_ros scd_master_reconnect)

install(TARGETS octree_builder_node scd_builder_ros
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
  add_rostest(test/builder/pipeline.test DEPENDENCIES octree_builder_node)
  # octomap_server's interface, called as octomap_msgs clients do (GetOctomap, clear_bbx, reconfigure).
  add_rostest(test/builder/octree_builder_services.test DEPENDENCIES octree_builder_node)
  add_rostest(test/builder/builder_faults.test DEPENDENCIES octree_builder_node)
  add_rostest(test/builder/builder_time_jump.test DEPENDENCIES octree_builder_node)
  add_rostest(test/builder/builder_projective.test DEPENDENCIES octree_builder_node)
endif()
