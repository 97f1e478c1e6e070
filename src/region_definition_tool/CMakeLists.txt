cmake_minimum_required(VERSION 3.10)
project(region_definition_tool)

find_package(catkin REQUIRED COMPONENTS geometry_msgs sensor_msgs std_msgs visualization_msgs)

catkin_python_setup()

catkin_package(CATKIN_DEPENDS geometry_msgs sensor_msgs std_msgs visualization_msgs)

catkin_install_python(PROGRAMS nodes/region_tool nodes/searchable_space_tool scripts/merge_clouds
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # pytest files (test/test_*.py) run through the workspace runner; rostests need a master.
  add_rostest(test/searchable_space_tool.test)
  add_rostest(test/region_tool.test)
  add_rostest(test/file_services_confined.test)
  add_rostest(test/merge_clouds.test)
  add_rostest(test/rviz_screenshot.test)
endif()
