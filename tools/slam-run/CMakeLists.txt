add_executable(slam-run main.cpp)
target_link_libraries(slam-run PRIVATE slam_algorithms slam_run slam_cli)
