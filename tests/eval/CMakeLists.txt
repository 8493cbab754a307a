find_package(nlohmann_json 3 REQUIRED)
slamfuse_add_tests(eval_tests reference_test.cpp metrics_test.cpp cli_test.cpp stream_test.cpp
                   LIBS slam_eval nlohmann_json::nlohmann_json)
target_compile_definitions(eval_tests PRIVATE EVAL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(eval_tests slam-eval)
