add_library(slam_errors INTERFACE)
target_include_directories(slam_errors INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/lib> $<INSTALL_INTERFACE:include>)
