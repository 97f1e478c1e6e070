cmake_minimum_required(VERSION 3.10)
project(wm_json_bridge)

# Pure Python package: the ROS-free core in src/wm_json_bridge, a thin rospy node in nodes/.
find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS
  nodes/${PROJECT_NAME}_node
  scripts/wm_to_regions
  scripts/wm_journal
  scripts/wm_report_updates
  scripts/wm_to_scene
  scripts/wm_validate
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY config schema
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # The pytest unit tests (test/test_*.py) run from the workspace test runner without a master.
  add_rostest(test/bridge_crash_restart.test)
  add_rostest(test/fleet.test)
  add_rostest(test/transient.test)
endif()
