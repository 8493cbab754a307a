# The built-in null and gt, and the table of algorithm modules loaded on first use (lib/algorithms).
add_executable(slam-run main.cpp)
target_link_libraries(slam-run PRIVATE slam_algorithms_builtin slam_algorithm_modules slam_run slam_cli)
