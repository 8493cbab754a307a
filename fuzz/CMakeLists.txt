# libFuzzer targets (configure with -DSLAMFUSE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++).
add_executable(fuzz_reader fuzz_reader.cpp)
target_compile_options(fuzz_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_reader PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_reader PRIVATE slam_stream)
