add_executable(slam-diagnose main.cpp)
target_link_libraries(slam-diagnose PRIVATE slam_cli slam_diagnose)
