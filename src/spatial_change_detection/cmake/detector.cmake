# Targets of the detector part (detector_node, the octree message conversions, tests). The
# ROS-free core and the detect CLI are the scd_core package.

# octomap_compat_msgs::Octomap <-> liboctomap trees, scd_msgs::OctomapDelta <-> OctreeDelta (used by the
# detector and the octree builder).
add_library(scd_ros_conversions src/delta_conversions.cpp src/octomap_conversions.cpp)
add_dependencies(scd_ros_conversions ${catkin_EXPORTED_TARGETS})
target_link_libraries(scd_ros_conversions ${catkin_LIBRARIES} ${OCTOMAP_LIBRARIES})

# Re-registration with a restarted roscore (detector and builder nodes).
add_library(scd_master_reconnect src/common/master_reconnect.cpp)
target_link_libraries(scd_master_reconnect ${catkin_LIBRARIES})

# The node: mode:=octree|regions, see README.
add_executable(detector_node
  src/node/camera_views.cpp
  src/node/cells_cloud.cpp
  src/node/changes_feed.cpp
  src/node/delta_feed.cpp
  src/node/detector_main.cpp
  src/node/detector_node.cpp
  src/node/outputs.cpp
  src/node/ros_params.cpp
)
add_dependencies(detector_node ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS} ${${PROJECT_NAME}_EXPORTED_TARGETS})
target_link_libraries(detector_node scd_ros_conversions scd_master_reconnect ${catkin_LIBRARIES})

install(TARGETS detector_node scd_master_reconnect scd_ros_conversions
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(scd_test_octomap_conversions test/test_octomap_conversions.cpp)
  target_link_libraries(scd_test_octomap_conversions scd_ros_conversions GTest::gtest_main)
  catkin_add_gtest(scd_test_cycle_pacer test/test_cycle_pacer.cpp)
  target_link_libraries(scd_test_cycle_pacer GTest::gtest_main)

  find_package(rostest REQUIRED)
  add_rostest(test/detector_octree.test DEPENDENCIES detector_node)
  add_rostest(test/detector_regions.test DEPENDENCIES detector_node)
  add_rostest(test/detector_searchable_params.test DEPENDENCIES detector_node)
  add_rostest(test/detector_cells_cloud.test DEPENDENCIES detector_node)
  add_rostest(test/detector_silence.test DEPENDENCIES detector_node)
  add_rostest(test/detector_head_on.test DEPENDENCIES detector_node)
  add_rostest(test/detector_fixed_camera.test DEPENDENCIES detector_node)
  add_rostest(test/detector_paced.test DEPENDENCIES detector_node)
  add_rostest(test/detector_incremental.test DEPENDENCIES detector_node octree_builder_node)
  # The detector's copy of the target map from the builder's deltas equals its full maps.
  add_rostest_gtest(scd_rostest_delta_copy test/delta_copy.test test/delta_copy_rostest.cpp src/node/delta_feed.cpp)
  add_dependencies(scd_rostest_delta_copy octree_builder_node)
  target_link_libraries(scd_rostest_delta_copy scd_ros_conversions ${catkin_LIBRARIES} ${GTEST_LIBRARIES})
  # Launches the documented examples (launch/, READMEs); needs scenario_sim and the builder.
  add_rostest(test/launch_examples.test DEPENDENCIES detector_node octree_builder_node)
endif()
