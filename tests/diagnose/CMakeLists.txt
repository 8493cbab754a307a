find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
slamfuse_add_tests(diagnose_tests enriched_stream.cpp correlation_test.cpp diagnose_test.cpp onset_test.cpp report_test.cpp run_numbers_test.cpp
                   bad_input_test.cpp LIBS slam_diagnose nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(diagnose_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
add_dependencies(diagnose_tests slam-diagnose stream-fixture slam-run slam-eval)
# The end-to-end case also uses slam-fuzz when it is built (it skips itself otherwise).

# Injected failures with real algorithms: each built whenever the tools and the algorithm folder it runs are.
if(TARGET slam-fuzz AND TARGET slam-convert)
  foreach(case lidar:pcl_baselines visual:orb teddy:orb)
    string(REPLACE ":" ";" parts ${case})
    list(GET parts 0 kind)
    list(GET parts 1 folder)
    if(NOT SLAMFUSE_ALGORITHMS OR folder IN_LIST SLAMFUSE_ALGORITHMS)
      slamfuse_add_tests(diagnose_injected_${kind}_tests injected_${kind}_test.cpp LIBS nlohmann_json::nlohmann_json)
      add_dependencies(diagnose_injected_${kind}_tests slam-diagnose slam-convert slam-fuzz slam-run slam-eval)
    endif()
  endforeach()
endif()
