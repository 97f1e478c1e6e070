cmake_minimum_required(VERSION 3.10)
project(openni2_camera_lite)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(catkin REQUIRED COMPONENTS camera_info_manager image_transport roscpp sensor_msgs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENNI2 REQUIRED libopenni2)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros
  CATKIN_DEPENDS camera_info_manager image_transport roscpp sensor_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS})

# ROS-free core: configuration, intrinsics and the OpenNI2 device wrapper.
add_library(${PROJECT_NAME}_core src/driver_config.cpp src/openni2_device.cpp)
target_include_directories(${PROJECT_NAME}_core SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_core ${OPENNI2_LIBRARIES})

# ROS glue: params, camera_info (camera_info_manager), image_transport publishing.
add_library(${PROJECT_NAME}_ros src/camera_info.cpp src/frame_publisher.cpp src/ros_params.cpp)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})

add_executable(${PROJECT_NAME}_node src/openni2_camera_lite_node.cpp)
target_link_libraries(${PROJECT_NAME}_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_node ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/record_when_ready
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # Debian's catkin links gtest without its main(); the unit tests use the stock one.
  find_package(GTest REQUIRED)
  find_package(rostest REQUIRED)
  catkin_add_gtest(${PROJECT_NAME}_test_driver_config test/test_driver_config.cpp)
  target_link_libraries(${PROJECT_NAME}_test_driver_config ${PROJECT_NAME}_core GTest::gtest_main)
  catkin_add_gtest(${PROJECT_NAME}_test_camera_info test/test_camera_info.cpp)
  target_link_libraries(${PROJECT_NAME}_test_camera_info ${PROJECT_NAME}_ros GTest::gtest_main)
  # Node tier (need a master): publishing through image_transport, and the static camera frames.
  add_rostest_gtest(${PROJECT_NAME}_test_frame_publisher test/frame_publisher.test
    test/test_frame_publisher.cpp)
  target_link_libraries(${PROJECT_NAME}_test_frame_publisher ${PROJECT_NAME}_ros ${catkin_LIBRARIES}
    ${GTEST_LIBRARIES})
  add_rostest(test/camera_frames.test)
endif()
