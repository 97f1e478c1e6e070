cmake_minimum_required(VERSION 3.10)
project(camera_calibration_3pt)

find_package(catkin REQUIRED)

catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS nodes/phase1_record_tool_points nodes/phase2_click_camera_points
  nodes/phase3_solve nodes/publish_calibration nodes/tf_filter_relay
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # pytest files (test/test_*.py) run through the workspace runner; rostests need a master.
  add_rostest(test/calibration_phases.test)
endif()
