add_executable(slam-convert main.cpp)
target_link_libraries(slam-convert PRIVATE slam_cli slam_stream slam_datasets)
