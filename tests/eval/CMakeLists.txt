find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
slamfuse_add_tests(eval_tests reference_test.cpp metrics_test.cpp cli_test.cpp stream_test.cpp input_metrics_test.cpp
                   LIBS slam_eval nlohmann_json::nlohmann_json opencv_core opencv_imgproc
                   opencv_imgcodecs)
target_include_directories(eval_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(eval_tests PRIVATE EVAL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(eval_tests slam-eval)
