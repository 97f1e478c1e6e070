cmake_minimum_required(VERSION 3.10)
project(pcd_change_detector)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED)
# Only the PCL modules the prototype uses: fewer headers, faster builds on small machines.
find_package(PCL REQUIRED COMPONENTS common io octree filters sample_consensus search segmentation)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  DEPENDS PCL
)

include_directories(include ${catkin_INCLUDE_DIRS})
include_directories(SYSTEM ${PCL_INCLUDE_DIRS})

# ROS-free core: the pipeline stages.
add_library(${PROJECT_NAME}_core src/change_detector.cpp)
target_link_libraries(${PROJECT_NAME}_core ${PCL_LIBRARIES})

# Command-line tool: rosrun pcd_change_detector pcd_change_detector --model M --target T --out-dir D
add_executable(${PROJECT_NAME} src/pcd_change_detector_main.cpp)
target_link_libraries(${PROJECT_NAME} ${PROJECT_NAME}_core ${PCL_LIBRARIES})

install(TARGETS ${PROJECT_NAME} ${PROJECT_NAME}_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(DIRECTORY include/${PROJECT_NAME}/
  DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME} test/test_change_detector.cpp)
  target_link_libraries(test_${PROJECT_NAME} ${PROJECT_NAME}_core ${PCL_LIBRARIES})
endif()
