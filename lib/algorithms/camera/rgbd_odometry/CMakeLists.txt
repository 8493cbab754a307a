# rgbd-odometry (OpenCV's rgbd module) on the RGB-D front end of ../ (rgbd_frames).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d rgbd)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_sources(${SLAMFUSE_ALGORITHM_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/odometry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/rgbd_odometry.cpp)
target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC slam_geometry opencv_core opencv_imgproc opencv_calib3d opencv_rgbd
  Eigen3::Eigen)
slamfuse_algorithm_names(rgbd-odometry)
