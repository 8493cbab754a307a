# The aloam adapter, built inside the image: upstream's three node mains as they are (its catkin CMake is not
# used), each a shared library of its own on the ROS stand-in (images/common/ros-standin), with Debian's
# ROS message and time headers, PCL, Ceres and Eigen, and slamfuse's adapter package.
cmake_minimum_required(VERSION 3.25)
project(aloam_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
find_package(slamfuse 0.1 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters kdtree) # not io: its VTK wants MPI; pcl_conversions only includes its header
find_package(Ceres REQUIRED)
find_package(Eigen3 REQUIRED)
set(ALOAM_SOURCE "" CACHE PATH "upstream's source folder")
set(ROS_STANDIN_SOURCE "" CACHE PATH "the ROS stand-in's folder")
add_subdirectory(${ROS_STANDIN_SOURCE} ros-standin)
find_library(ROSTIME rostime REQUIRED)

# One node: upstream's src/NODE.cpp (ros_standin_node: main renamed, ENTRY alone exported). The three nodes
# define the same globals (systemInited, mBuf, laserCloudCornerLast, ...): hidden, each library keeps its own.
function(aloam_node name source entry)
  ros_standin_node(${name} ${ALOAM_SOURCE}/src/${source} ${entry})
  target_compile_options(${name} PRIVATE -O3 -g -Wall) # upstream's flags
  target_include_directories(${name} PRIVATE ${ALOAM_SOURCE}/include ${ALOAM_SOURCE}/src ${PCL_INCLUDE_DIRS})
  target_link_libraries(${name} PRIVATE ${ROSTIME} ${PCL_LIBRARIES} Ceres::ceres Eigen3::Eigen)
endfunction()
aloam_node(aloam_scan_registration scanRegistration.cpp aloam_scan_registration_main)
aloam_node(aloam_laser_odometry laserOdometry.cpp aloam_laser_odometry_main)
aloam_node(aloam_laser_mapping laserMapping.cpp aloam_laser_mapping_main)

# The adapter's ROS side: C++17 (Debian's message headers use std::allocator<T>::rebind, gone in C++20).
add_library(aloam_nodes STATIC aloam_nodes.cpp)
set_target_properties(aloam_nodes PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_compile_options(aloam_nodes PRIVATE -Wall -Wextra)
target_include_directories(aloam_nodes PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(aloam_nodes PUBLIC ros_standin ${ROSTIME} ${PCL_LIBRARIES} Eigen3::Eigen
                      PRIVATE aloam_scan_registration aloam_laser_odometry aloam_laser_mapping)
add_executable(aloam-adapter aloam_adapter.cpp)
set_target_properties(aloam-adapter PROPERTIES OUTPUT_NAME slam-adapter)
target_include_directories(aloam-adapter PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common/loam-scan)
target_link_libraries(aloam-adapter PRIVATE slamfuse::adapter aloam_nodes)
install(TARGETS aloam-adapter RUNTIME DESTINATION bin)
