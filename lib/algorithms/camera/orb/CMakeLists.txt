# orb: sparse ORB visual odometry (OpenCV features and PnP, Ceres bundle adjustment).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d calib3d)
find_package(Ceres REQUIRED)
set(ORB_DIR ${CMAKE_CURRENT_SOURCE_DIR})
target_sources(${SLAMFUSE_ALGORITHM_TARGET} PRIVATE
  ${ORB_DIR}/camera.cpp ${ORB_DIR}/frame.cpp ${ORB_DIR}/map.cpp ${ORB_DIR}/matching.cpp
  ${ORB_DIR}/pose.cpp ${ORB_DIR}/bundle.cpp ${ORB_DIR}/two_view.cpp ${ORB_DIR}/vocabulary.cpp ${ORB_DIR}/places.cpp
  ${ORB_DIR}/odometry.cpp ${ORB_DIR}/orb.cpp)
target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC slam_geometry Eigen3::Eigen
  opencv_core opencv_imgproc opencv_features2d opencv_calib3d Ceres::ceres)
slamfuse_algorithm_names(orb)
