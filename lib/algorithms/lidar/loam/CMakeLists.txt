# loam (LOAM-style feature odometry) on the LiDAR front end of ../.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
target_sources(${SLAMFUSE_ALGORITHM_TARGET} PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/rings.cpp ${CMAKE_CURRENT_SOURCE_DIR}/features.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/feature_map.cpp ${CMAKE_CURRENT_SOURCE_DIR}/residuals.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/registration.cpp ${CMAKE_CURRENT_SOURCE_DIR}/odometry.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/loam.cpp)
target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC Eigen3::Eigen TBB::tbb)
slamfuse_algorithm_names(loam)
