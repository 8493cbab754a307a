find_package(CLI11 REQUIRED)
add_library(slam_cli STATIC cli.cpp interrupt.cpp options.cpp progress.cpp)
target_link_libraries(slam_cli PUBLIC slam_errors slam_stream CLI11::CLI11)
