cmake_minimum_required(VERSION 3.10)
project(spatial_change_detection)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  diagnostic_msgs
  dynamic_reconfigure
  geometry_msgs
  message_filters
  octomap_compat_msgs
  roscpp
  scd_core
  scd_msgs
  sensor_msgs
  std_msgs
  std_srvs
  tf2
  tf2_ros
  visualization_msgs
)
find_package(octomap REQUIRED)

generate_dynamic_reconfigure_options(cfg/Detector.cfg cfg/OctreeBuilder.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES scd_ros_conversions scd_builder_ros
  CATKIN_DEPENDS
    diagnostic_msgs dynamic_reconfigure geometry_msgs message_filters
    octomap_compat_msgs roscpp scd_core scd_msgs sensor_msgs std_msgs std_srvs tf2 tf2_ros visualization_msgs
  DEPENDS OCTOMAP
)

include_directories(include ${catkin_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})

# Each part of the package keeps its targets, tests and installs in a file of its own.
include(cmake/detector.cmake)
include(cmake/builder.cmake)
