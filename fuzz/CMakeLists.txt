# libFuzzer targets (configure with -DSLAMFUSE_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++; `make fuzz`): one per
# parser of outside input, each linked with the library the tools use. The libraries are instrumented
# too (the top CMakeLists.txt); scripts/run-fuzz.sh runs them, docs/benchmarks.md says how.
function(slamfuse_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
endfunction()
slamfuse_fuzz_target(fuzz_reader slam_stream)
slamfuse_fuzz_target(fuzz_config slam_fuzz_config)
slamfuse_fuzz_target(fuzz_trajectory slam_geometry)
slamfuse_fuzz_target(fuzz_dataset_text slam_dataset_files)
slamfuse_fuzz_target(fuzz_protocol slam_adapter)
slamfuse_fuzz_target(fuzz_calibration slam_dataset_files)
set(SLAMFUSE_FUZZ_TARGETS fuzz_reader fuzz_config fuzz_trajectory fuzz_dataset_text fuzz_protocol fuzz_calibration)
add_custom_target(fuzz_targets DEPENDS ${SLAMFUSE_FUZZ_TARGETS})
