slamfuse_add_tests(fuzz_tests helpers.cpp config_test.cpp camera_test.cpp lidar_test.cpp depth_imu_test.cpp
                   stream_test.cpp slamfuse_format_test.cpp slamfuse_filters_test.cpp
                   LIBS slam_fuzz slam_fuzz_images opencv_imgcodecs)
add_dependencies(fuzz_tests slam-fuzz stream-fixture)

# Baseline of the blur benchmark: cv::blur on the frames of a stream, in a loop (scripts/bench-fuzz.sh).
add_executable(fuzz-bench-baseline bench_baseline.cpp)
target_link_libraries(fuzz-bench-baseline PRIVATE slam_fuzz slam_fuzz_images slam_stream)
