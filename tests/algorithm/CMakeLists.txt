find_package(nlohmann_json 3 REQUIRED)
slamfuse_add_tests(test_algorithm test_params.cpp test_visual_rig.cpp LIBS slam_algorithms slam_algorithm nlohmann_json::nlohmann_json)
# docs/algorithms.md is generated from the parameter tables: it must say what `slam-run --list` says.
add_test(NAME "algorithms-doc-up-to-date"
         COMMAND sh -c "$<TARGET_FILE:slam-run> --list --list-format markdown | diff -u ${CMAKE_SOURCE_DIR}/docs/algorithms.md -")
