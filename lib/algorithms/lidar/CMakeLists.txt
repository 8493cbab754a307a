# The LiDAR front end shared by kiss, loam and the PCL baselines: scans and the slam-run adapter (frame),
# preprocessing, deskewing, the voxel map, the constant-velocity motion model, normal equations and the
# spread of points.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_sources(${SLAMFUSE_ALGORITHM_TARGET} PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/frame.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/preprocess.cpp ${CMAKE_CURRENT_SOURCE_DIR}/deskew.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/voxel_map.cpp)
target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC slam_geometry Eigen3::Eigen)
