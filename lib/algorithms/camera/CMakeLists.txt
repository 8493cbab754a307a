# The camera front end shared by orb, rgbd-odometry and kinfu: one undistortion (radtan and equidistant),
# pose conversions between Eigen and OpenCV, and the RGB-D front end of rgbd-odometry and kinfu
# (rgbd_frames: camera + registered depth checked, frames paired, the slam-run adapter).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_sources(${SLAMFUSE_ALGORITHM_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/undistortion.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cv_pose.cpp ${CMAKE_CURRENT_SOURCE_DIR}/rgbd_frames.cpp)
target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC slam_geometry opencv_core opencv_imgproc opencv_calib3d Eigen3::Eigen)
