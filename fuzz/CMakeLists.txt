# libFuzzer targets of the loaders (issue 12), built outside catkin with clang, AddressSanitizer and
# UBSan. scripts/fuzz.sh configures and runs them; see fuzz/README.md.
cmake_minimum_required(VERSION 3.10)
project(scd_fuzz CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Where catkin put the generated octomap_compat_msgs headers (devel/include of a built workspace).
set(SCD_MSG_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../devel/include" CACHE PATH "generated message headers")
if(NOT EXISTS "${SCD_MSG_INCLUDE_DIR}/octomap_compat_msgs/Octomap.h")
  message(FATAL_ERROR "${SCD_MSG_INCLUDE_DIR}/octomap_compat_msgs/Octomap.h missing: build the workspace first")
endif()

find_package(octomap REQUIRED)
find_package(yaml-cpp REQUIRED)

set(SRC_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../src")
# Every UBSan finding aborts, so libFuzzer records it as a crash instead of printing and going on.
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)

# The whole ROS-free core (the loaders call the detector's validation), instrumented for coverage.
file(GLOB CORE_SOURCES "${SRC_DIR}/scd_core/src/*.cpp")
add_library(scd_core_fuzz STATIC ${CORE_SOURCES} "${SRC_DIR}/spatial_change_detection/src/octomap_conversions.cpp")
target_include_directories(scd_core_fuzz PUBLIC "${SRC_DIR}/scd_core/include" ${OCTOMAP_INCLUDE_DIRS})
target_include_directories(scd_core_fuzz SYSTEM PUBLIC "${SRC_DIR}/spatial_change_detection/include"
                           "${SCD_MSG_INCLUDE_DIR}")
target_compile_options(scd_core_fuzz PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_libraries(scd_core_fuzz PUBLIC ${OCTOMAP_LIBRARIES} ${YAML_CPP_LIBRARIES})

function(add_fuzzer name source)
  add_executable(${name} targets/${source})
  target_link_libraries(${name} scd_core_fuzz)
  target_link_options(${name} PRIVATE ${SANITIZE} -fsanitize=fuzzer)
endfunction()

add_fuzzer(fuzz_octree_bt fuzz_octree_file.cpp)
target_compile_definitions(fuzz_octree_bt PRIVATE FUZZ_BINARY_FILE=1)
add_fuzzer(fuzz_octree_ot fuzz_octree_file.cpp)
target_compile_definitions(fuzz_octree_ot PRIVATE FUZZ_BINARY_FILE=0)
add_fuzzer(fuzz_regions_yaml fuzz_regions_yaml.cpp)
add_fuzzer(fuzz_searchable_yaml fuzz_searchable_yaml.cpp)
add_fuzzer(fuzz_octomap_msg fuzz_octomap_msg.cpp)
# roscpp_serialization and rostime: the message's wire (de)serialisation and its header stamp.
target_link_libraries(fuzz_octomap_msg roscpp_serialization rostime cpp_common)

# Not a fuzzer: writes the octree seeds of corpus/ with liboctomap (scripts/fuzz.sh --seeds).
add_executable(make_seeds tools/make_seeds.cpp)
target_include_directories(make_seeds SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(make_seeds ${OCTOMAP_LIBRARIES})
