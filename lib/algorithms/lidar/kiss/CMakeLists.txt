# kiss (KISS-ICP) on the LiDAR front end of ../.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
target_sources(${SLAMFUSE_ALGORITHM_TARGET} PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/adaptive_threshold.cpp ${CMAKE_CURRENT_SOURCE_DIR}/registration.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/odometry.cpp ${CMAKE_CURRENT_SOURCE_DIR}/kiss.cpp)
target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC slam_geometry Eigen3::Eigen TBB::tbb)
slamfuse_algorithm_names(kiss)
