add_executable(slam-fuzz main.cpp)
target_link_libraries(slam-fuzz PRIVATE slam_cli slam_fuzz slam_stream)
