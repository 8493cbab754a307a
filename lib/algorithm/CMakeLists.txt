# The algorithm interface, its typed parameter tables and the registry: what every algorithm (built in or
# behind an adapter) and the driver share. Below lib/run and lib/algorithms; needs no command-line layer.
find_package(nlohmann_json 3 REQUIRED)
add_library(slam_algorithm STATIC params.cpp registry.cpp)
target_link_libraries(slam_algorithm PUBLIC slam_errors slam_stream PRIVATE nlohmann_json::nlohmann_json)
