add_executable(fault-adapter fault_adapter.cpp)
target_link_libraries(fault-adapter PRIVATE slam_adapter slam_cli)
slamfuse_add_tests(test_run test_params.cpp test_protocol.cpp test_process.cpp test_slam_run.cpp test_failures.cpp
  test_start_failures.cpp test_shm.cpp run_support.cpp LIBS slam_algorithms slam_run slam_cli)
add_dependencies(test_run slam-run slam-adapter slam-convert fault-adapter stream-fixture)
# The direct-call baseline of scripts/bench-run.sh.
add_executable(run-bench run_bench.cpp)
target_link_libraries(run-bench PRIVATE slam_algorithms slam_adapter slam_cli)
# The adapter package built out of tree and driven by slam-run (cmake/install.cmake, examples/adapter/).
add_test(NAME run-adapter-package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/adapter_package.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
