cmake_minimum_required(VERSION 3.10)
project(octomap_file_tools)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS scripts/file2octomap_msg scripts/octomap_msg2file
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(octomap REQUIRED)
  find_package(rostest REQUIRED)
  # liboctomap-built reference for the Python round-trip tests (test/test_*.py find it in devel).
  # A test-only program: it is never installed.
  #catkin_lint: ignore uninstalled_target
  add_executable(octree_fixture_tool test/octree_fixture_tool.cpp)
  target_include_directories(octree_fixture_tool SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(octree_fixture_tool ${OCTOMAP_LIBRARIES})
  set_target_properties(octree_fixture_tool PROPERTIES CXX_STANDARD 17)
  add_rostest(test/file_tools_roundtrip.test DEPENDENCIES octree_fixture_tool)
endif()
