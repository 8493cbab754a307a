# gicp and ndt: PCL baselines. Debian's PCLConfig.cmake drags in VTK (whose MPI targets fail to configure
# here), so the few PCL libraries needed are found directly; PCL's headers are seen by pcl_odometry.cpp
# alone, as system headers (GCC 12 still warns inside the Eigen code PCL instantiates: those two warnings are
# off for this file).
find_path(SLAMFUSE_PCL_INCLUDE pcl/registration/gicp.h PATH_SUFFIXES pcl-1.14 pcl-1.13 pcl-1.12 pcl-1.11 REQUIRED)
foreach(lib pcl_registration pcl_features pcl_filters pcl_search pcl_kdtree pcl_common)
  find_library(SLAMFUSE_LIB_${lib} ${lib} REQUIRED)
  target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC ${SLAMFUSE_LIB_${lib}})
endforeach()
find_library(SLAMFUSE_LIB_flann_cpp flann_cpp REQUIRED)
target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC ${SLAMFUSE_LIB_flann_cpp})
target_sources(${SLAMFUSE_ALGORITHM_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/pcl_odometry.cpp)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/pcl_odometry.cpp TARGET_DIRECTORY ${SLAMFUSE_ALGORITHM_TARGET}
  PROPERTIES COMPILE_OPTIONS "-isystem${SLAMFUSE_PCL_INCLUDE};-Wno-array-bounds;-Wno-maybe-uninitialized")
slamfuse_algorithm_names(gicp ndt)
