# The lego-loam adapter, built inside the image: upstream's four node sources as they are after patches/ (its
# catkin CMake is not used), each a shared library of its own on the ROS stand-in
# (images/common/ros-standin), with Debian's ROS message and time headers, PCL, OpenCV's core, GTSAM 4.2.0
# (built in the image) and slamfuse's adapter package. cloud_msgs/cloud_info.h comes from upstream's .msg
# through Debian's gencpp, as catkin would make it.
cmake_minimum_required(VERSION 3.25)
project(lego_loam_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
find_package(slamfuse 0.1 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters kdtree search) # not io: its VTK wants MPI
# pcl_registration (mapOptimization's ICP, precompiled there for PointXYZI) by name: its CMake component
# brings features, 2d and so VTK's config, which fails without MPI.
find_library(PCL_REGISTRATION pcl_registration REQUIRED)
# OpenCV's core alone: Debian's libopencv-core-dev has no CMake config (libopencv-dev, all of OpenCV, has).
find_library(OPENCV_CORE opencv_core REQUIRED)
find_path(OPENCV_INCLUDE opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_package(GTSAM 4.2 REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(LEGO_SOURCE "" CACHE PATH "upstream's source folder")
set(ROS_STANDIN_SOURCE "" CACHE PATH "the ROS stand-in's folder")
add_subdirectory(${ROS_STANDIN_SOURCE} ros-standin)
find_library(ROSTIME rostime REQUIRED)

# cloud_msgs/cloud_info.h from upstream's cloud_msgs/msg/cloud_info.msg (its Header from Debian's std_msgs).
set(GENCPP /usr/lib/gencpp/gen_cpp.py)
set(CLOUD_INFO_H ${CMAKE_CURRENT_BINARY_DIR}/msgs/cloud_msgs/cloud_info.h)
add_custom_command(
    OUTPUT ${CLOUD_INFO_H}
    COMMAND ${Python3_EXECUTABLE} ${GENCPP} ${LEGO_SOURCE}/cloud_msgs/msg/cloud_info.msg -p cloud_msgs
            -o ${CMAKE_CURRENT_BINARY_DIR}/msgs/cloud_msgs -e /usr/share/gencpp
            -Icloud_msgs:${LEGO_SOURCE}/cloud_msgs/msg -Istd_msgs:/usr/share/std_msgs/msg
    DEPENDS ${LEGO_SOURCE}/cloud_msgs/msg/cloud_info.msg
    COMMENT "gencpp: cloud_msgs/cloud_info.h")
add_custom_target(cloud_msgs_gencpp DEPENDS ${CLOUD_INFO_H})

# One node: upstream's src/NODE.cpp (ros_standin_node: main renamed, ENTRY and the EXTRA symbols alone
# exported). The four nodes define the same names (utility.h's inline globals, each class's helpers):
# hidden, each library keeps its own.
function(lego_node name source entry)
  ros_standin_node(${name} ${LEGO_SOURCE}/LeGO-LOAM/src/${source} ${entry} EXPORTS ${ARGN})
  add_dependencies(${name} cloud_msgs_gencpp)
  target_compile_options(${name} PRIVATE -O3) # upstream's flags
  target_include_directories(${name} PRIVATE ${LEGO_SOURCE}/LeGO-LOAM/include ${CMAKE_CURRENT_BINARY_DIR}/msgs
                             ${PCL_INCLUDE_DIRS} ${OPENCV_INCLUDE})
  target_link_libraries(${name} PRIVATE ${ROSTIME} ${PCL_LIBRARIES} ${PCL_REGISTRATION} ${OPENCV_CORE} gtsam Eigen3::Eigen)
endfunction()
lego_node(lego_image_projection imageProjection.cpp lego_image_projection_main)
lego_node(lego_feature_association featureAssociation.cpp lego_feature_association_main)
lego_node(lego_map_optimization mapOptmization.cpp lego_map_optimization_main "lego_loam_key_poses()")
lego_node(lego_transform_fusion transformFusion.cpp lego_transform_fusion_main)

# The adapter's ROS side: C++17 (Debian's message headers use std::allocator<T>::rebind, gone in C++20).
add_library(lego_nodes STATIC lego_nodes.cpp)
set_target_properties(lego_nodes PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_compile_options(lego_nodes PRIVATE -Wall -Wextra)
target_include_directories(lego_nodes PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(lego_nodes PUBLIC ros_standin ${ROSTIME} ${PCL_LIBRARIES} Eigen3::Eigen
                      PRIVATE lego_image_projection lego_feature_association lego_map_optimization
                              lego_transform_fusion)
add_executable(lego-loam-adapter lego_loam_adapter.cpp)
set_target_properties(lego-loam-adapter PROPERTIES OUTPUT_NAME slam-adapter)
target_link_libraries(lego-loam-adapter PRIVATE slamfuse::adapter lego_nodes)
install(TARGETS lego-loam-adapter RUNTIME DESTINATION bin)
