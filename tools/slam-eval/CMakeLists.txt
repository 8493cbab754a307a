if(NOT TARGET slam_bag) # also when SLAMFUSE_ONLY leaves lib/bag out
  add_subdirectory(${CMAKE_SOURCE_DIR}/lib/bag ${CMAKE_BINARY_DIR}/lib/bag)
endif()
if(NOT TARGET slam_plot)
  add_subdirectory(${CMAKE_SOURCE_DIR}/lib/plot ${CMAKE_BINARY_DIR}/lib/plot)
endif()
add_executable(slam-eval main.cpp)
target_link_libraries(slam-eval PRIVATE slam_cli slam_eval slam_plot slam_bag)
# In-process timings for scripts/bench-eval.sh (not installed).
add_executable(slam-eval-bench bench.cpp)
target_link_libraries(slam-eval-bench PRIVATE slam_eval)
# In-process parse time per line against a plain std::from_chars loop (scripts/bench-startup.sh).
add_executable(trajectory-parse-bench parse_bench.cpp)
target_link_libraries(trajectory-parse-bench PRIVATE slam_geometry)
