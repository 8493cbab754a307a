# Image files are decoded by lib/stream's module slamfuse-image-codec.so (stream/image_codec.hpp).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# PCL's PCD reader and writer only in the module slamfuse-pcd.so (common/pcd_codec.hpp), loaded on the first
# PCD file: libpcl_io brings VTK and OpenNI. Debian's PCLConfig.cmake drags in VTK's CMake (see
# lib/algorithms/lidar/pcl_baselines), so the two libraries are found directly, the headers as system ones.
find_path(SLAMFUSE_PCL_IO_INCLUDE pcl/io/pcd_io.h PATH_SUFFIXES pcl-1.14 pcl-1.13 pcl-1.12 pcl-1.11 REQUIRED)
find_library(SLAMFUSE_LIB_pcl_io pcl_io REQUIRED)
find_library(SLAMFUSE_LIB_pcl_common_io pcl_common REQUIRED)
slamfuse_add_module(pcd common/pcd_codec.cpp)
target_link_libraries(slamfuse-pcd PRIVATE ${SLAMFUSE_LIB_pcl_io} ${SLAMFUSE_LIB_pcl_common_io} Eigen3::Eigen)
target_include_directories(slamfuse-pcd SYSTEM PRIVATE ${SLAMFUSE_PCL_IO_INCLUDE})
# GCC 12 still warns inside the Eigen code PCL's headers instantiate (as for pcl_baselines).
target_compile_options(slamfuse-pcd PRIVATE "$<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds;-Wno-maybe-uninitialized>")
find_package(yaml-cpp REQUIRED) # calibration files (scripts/packages/build.txt)
# ROS bags (lib/bag), also when SLAMFUSE_ONLY leaves that folder out.
if(NOT TARGET slam_bag)
  add_subdirectory(${CMAKE_SOURCE_DIR}/lib/bag ${CMAKE_BINARY_DIR}/lib/bag)
endif()
# The parsers of the datasets' text and calibration files (stamps, index and IMU files, sensor.yaml,
# Kalibr camchains, KITTI calibration text) and the sensor descriptions they make: no OpenCV and no bags, so the libFuzzer targets
# on them (fuzz/) build without either.
add_library(slam_dataset_files STATIC
  common/files.cpp common/text.cpp common/stamps.cpp common/timed_files.cpp common/matrices.cpp
  common/sensors.cpp common/yaml_file.cpp common/calibration_yaml.cpp readers/kitti/calib.cpp)
target_link_libraries(slam_dataset_files PUBLIC slam_stream slam_geometry Eigen3::Eigen PRIVATE yaml-cpp)
add_library(slam_datasets STATIC
  common/frame_timing.cpp common/output.cpp common/image_file.cpp
  common/pcd.cpp common/stereo_frames.cpp common/timed_frames.cpp
  readers/kitti/oxts.cpp readers/kitti/velodyne.cpp readers/kitti/sequence.cpp
  readers/kitti/raw.cpp readers/kitti/odometry.cpp readers/kitti/kitti.cpp
  readers/tum/camera.cpp readers/tum/tum.cpp readers/euroc.cpp readers/uzh_fpv.cpp
  readers/rosbag/presets.cpp readers/rosbag/topics.cpp readers/rosbag/calibration.cpp readers/rosbag/rosbag.cpp
  readers/extracted.cpp
  synthetic/trajectory.cpp synthetic/scene.cpp synthetic/render.cpp synthetic/imu.cpp synthetic/generator.cpp
  export/export.cpp
 )
target_link_libraries(slam_datasets PUBLIC slam_dataset_files slam_stream slam_geometry Eigen3::Eigen
                      PRIVATE slam_modules slam_bag yaml-cpp)
slamfuse_uses_module(slam_datasets pcd)
