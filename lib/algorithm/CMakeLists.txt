# The algorithm interface, its typed parameter tables and the registry: what every algorithm (built in or
# behind an adapter) and the driver share. Below lib/run and lib/algorithms; needs no command-line layer.
# Position-independent: algorithm modules (lib/algorithms) link their own copy.
find_package(nlohmann_json 3 REQUIRED)
add_library(slam_algorithm STATIC params.cpp registry.cpp visual_rig.cpp)
set_target_properties(slam_algorithm PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(slam_algorithm PUBLIC slam_errors slam_stream slam_modules PRIVATE nlohmann_json::nlohmann_json)
