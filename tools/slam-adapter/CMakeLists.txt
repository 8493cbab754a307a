add_executable(slam-adapter main.cpp)
target_link_libraries(slam-adapter PRIVATE slam_algorithms slam_adapter)
