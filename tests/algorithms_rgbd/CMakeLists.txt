find_package(nlohmann_json 3 REQUIRED)
set(rgbd_tests test_rgbd.cpp)
set(rgbd_libs slam_stream nlohmann_json::nlohmann_json)
# The undistortion unit test calls the RGB-D front end (lib/algorithms/camera/) directly (when rgbd_odometry or kinfu is built);
# the distortion formula it checks against is shared with orb's test.
if(NOT SLAMFUSE_ALGORITHMS OR "rgbd_odometry" IN_LIST SLAMFUSE_ALGORITHMS OR "kinfu" IN_LIST SLAMFUSE_ALGORITHMS)
  list(APPEND rgbd_tests test_undistort.cpp)
  list(APPEND rgbd_libs slam_algorithms)
endif()
slamfuse_add_tests(test_algorithms_rgbd ${rgbd_tests} LIBS ${rgbd_libs})
target_include_directories(test_algorithms_rgbd PRIVATE ${CMAKE_SOURCE_DIR}/tests/algorithms_orb)
add_dependencies(test_algorithms_rgbd slam-convert slam-run slam-eval slam-fuzz)
