add_executable(slam-eval main.cpp)
target_link_libraries(slam-eval PRIVATE slam_cli slam_eval)
