# The adapter package: what an adapter built out of tree links (find_package(slamfuse) ->
# slamfuse::adapter), e.g. inside a container image from a copy of the project's sources:
#   cmake -S slamfuse -B build -DSLAMFUSE_ADAPTER_ONLY=ON && cmake --build build && cmake --install build
# It needs only Threads and nlohmann-json (header-only); no CLI11, OpenCV or PCL.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SLAMFUSE_PACKAGE_TARGETS slam_errors slam_stream slam_modules slam_algorithm slam_adapter)
foreach(target ${SLAMFUSE_PACKAGE_TARGETS})
  string(REPLACE "slam_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/slamfuse>)
  target_compile_features(${target} INTERFACE cxx_std_20) # the headers use std::span, concepts
endforeach()
install(TARGETS ${SLAMFUSE_PACKAGE_TARGETS} EXPORT slamfuseTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

set(include_root ${CMAKE_INSTALL_INCLUDEDIR}/slamfuse)
foreach(dir errors stream modules algorithm)
  install(DIRECTORY lib/${dir}/ DESTINATION ${include_root}/${dir} FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES lib/run/adapter.hpp lib/run/clock.hpp lib/run/fifo.hpp lib/run/input_watch.hpp lib/run/protocol.hpp
              lib/run/runner.hpp lib/run/shm.hpp DESTINATION ${include_root}/run)
install(FILES ${CMAKE_BINARY_DIR}/generated/slamfuse/version.hpp DESTINATION ${include_root}/slamfuse)

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/slamfuse)
install(EXPORT slamfuseTargets NAMESPACE slamfuse:: DESTINATION ${config_dir})
configure_package_config_file(cmake/slamfuseConfig.cmake.in ${CMAKE_BINARY_DIR}/slamfuseConfig.cmake
                              INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/slamfuseConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/slamfuseConfig.cmake ${CMAKE_BINARY_DIR}/slamfuseConfigVersion.cmake
        DESTINATION ${config_dir})
