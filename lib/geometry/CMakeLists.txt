find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(slam_geometry STATIC lie.cpp se3.cpp trajectory.cpp trajectory_read.cpp trajectory_write.cpp)
set_target_properties(slam_geometry PROPERTIES POSITION_INDEPENDENT_CODE ON) # linked into algorithm modules
target_link_libraries(slam_geometry PUBLIC slam_stream Eigen3::Eigen)
