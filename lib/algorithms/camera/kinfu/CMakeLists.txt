# kinfu: KinectFusion from OpenCV's unguarded pieces (TSDF volume, ICPOdometry); see
# docs/algorithms-dense.md for why not cv::kinfu::KinFu. It runs on the RGB-D front end of ../ (rgbd_frames).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d rgbd)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_sources(${SLAMFUSE_ALGORITHM_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fusion.cpp ${CMAKE_CURRENT_SOURCE_DIR}/kinfu.cpp)
target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC slam_geometry opencv_core opencv_imgproc opencv_calib3d opencv_rgbd
  Eigen3::Eigen)
slamfuse_algorithm_names(kinfu)
