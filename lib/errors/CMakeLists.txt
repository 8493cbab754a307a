# Error kinds, exit codes and the one function that reports them: below every other library.
add_library(slam_errors STATIC report.cpp)
target_include_directories(slam_errors PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/lib> $<INSTALL_INTERFACE:include/slamfuse>)
set_target_properties(slam_errors PROPERTIES POSITION_INDEPENDENT_CODE ON) # linked into algorithm modules
