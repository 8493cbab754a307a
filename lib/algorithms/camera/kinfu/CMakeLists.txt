# kinfu: KinectFusion from OpenCV's unguarded pieces (TSDF volume, ICPOdometry); see
# docs/algorithms-dense.md for why not cv::kinfu::KinFu. It shares the RGB-D front end of rgbd_odometry,
# whose folder adds it unless that folder is left out of the build.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d rgbd)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_sources(slam_algorithms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fusion.cpp ${CMAKE_CURRENT_SOURCE_DIR}/kinfu.cpp)
if(SLAMFUSE_ALGORITHMS AND NOT "rgbd_odometry" IN_LIST SLAMFUSE_ALGORITHMS)
  target_sources(slam_algorithms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../rgbd_odometry/rgbd_frames.cpp)
endif()
target_link_libraries(slam_algorithms PUBLIC slam_geometry opencv_core opencv_imgproc opencv_calib3d opencv_rgbd
  Eigen3::Eigen)
