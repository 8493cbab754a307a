# The built-in null and gt, and the table of algorithm modules loaded on first use (lib/algorithms).
add_executable(slam-adapter main.cpp)
target_link_libraries(slam-adapter PRIVATE slam_algorithms_builtin slam_algorithm_modules slam_adapter)
