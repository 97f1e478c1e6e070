cmake_minimum_required(VERSION 3.10)
project(openni2_camera_lite)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS roscpp sensor_msgs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENNI2 REQUIRED libopenni2)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS roscpp sensor_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: configuration, intrinsics and the OpenNI2 device wrapper.
add_library(${PROJECT_NAME}_core src/driver_config.cpp src/openni2_device.cpp)
target_include_directories(${PROJECT_NAME}_core SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core ${OPENNI2_LIBRARIES})

add_executable(${PROJECT_NAME}_node
  src/camera_publisher.cpp src/openni2_camera_lite_node.cpp src/ros_params.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_core ${catkin_LIBRARIES})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/camera_frames_publisher scripts/record_when_ready
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Debian's catkin links gtest without its main(); the test uses the stock one.
  find_package(GTest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_test_driver_config test/test_driver_config.cpp)
  target_link_libraries(${PROJECT_NAME}_test_driver_config ${PROJECT_NAME}_core
    GTest::gtest_main)
endif()
