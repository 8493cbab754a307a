# The flat-ground diagnosis (flat_ground.cpp), built inside slamfuse/kiss-icp by run.sh.
cmake_minimum_required(VERSION 3.25)
project(kiss_icp_flat_ground LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(slamfuse 0.1 REQUIRED)
add_subdirectory(/src/kiss-icp-4bd9a10/cpp/kiss_icp kiss_icp)
add_executable(flat_ground flat_ground.cpp)
target_compile_options(flat_ground PRIVATE -Wall -Wextra)
target_link_libraries(flat_ground PRIVATE slamfuse::stream kiss_icp_pipeline)
