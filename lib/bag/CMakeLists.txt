# ROS 1 bags through Debian's librosbag_storage (scripts/packages/build.txt). The Debian package's pkg-config
# and CMake files want a ROS build environment, so the libraries are found by name and the include folders
# of its header-only dependencies (pluginlib and what it includes) are listed here.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
foreach(lib rosbag_storage roslz4 rostime roscpp_serialization cpp_common console_bridge boost_filesystem)
  find_library(SLAMFUSE_${lib}_LIB ${lib} REQUIRED)
  list(APPEND SLAMFUSE_ROSBAG_LIBS ${SLAMFUSE_${lib}_LIB})
endforeach()
find_path(SLAMFUSE_ROSBAG_INCLUDE rosbag/bag.h REQUIRED)
add_library(slamfuse_rosbag INTERFACE)
target_link_libraries(slamfuse_rosbag INTERFACE ${SLAMFUSE_ROSBAG_LIBS})
target_include_directories(slamfuse_rosbag SYSTEM INTERFACE ${SLAMFUSE_ROSBAG_INCLUDE}
  ${SLAMFUSE_ROSBAG_INCLUDE}/pluginlib ${SLAMFUSE_ROSBAG_INCLUDE}/class_loader
  ${SLAMFUSE_ROSBAG_INCLUDE}/ament_index_cpp ${SLAMFUSE_ROSBAG_INCLUDE}/rcpputils
  ${SLAMFUSE_ROSBAG_INCLUDE}/rcutils)

# The module slamfuse-rosbag.so: the files that include ROS message headers (bag.cpp behind reader.hpp),
# C++17 (the headers use std::allocator<void>::rebind). Only a program that opens a bag loads it, and ROS.
slamfuse_add_module(rosbag bag.cpp decode_pose.cpp decode_cloud.cpp decode_image.cpp points.cpp types.cpp)
set_target_properties(slamfuse-rosbag PROPERTIES CXX_STANDARD 17)
target_link_libraries(slamfuse-rosbag PRIVATE slamfuse_rosbag opencv_core opencv_imgcodecs)
target_include_directories(slamfuse-rosbag PRIVATE ${OpenCV_INCLUDE_DIRS})

# Bag (open.cpp: loads the module on first use), trajectories and stream records from bags: no ROS.
add_library(slam_bag STATIC open.cpp types.cpp points.cpp trajectory.cpp stream.cpp transforms.cpp)
target_link_libraries(slam_bag PUBLIC slam_modules slam_stream slam_geometry)
slamfuse_uses_module(slam_bag rosbag)
