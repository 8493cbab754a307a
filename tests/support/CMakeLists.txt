add_library(slam_test_streams STATIC sample_streams.cpp run_output.cpp)
target_include_directories(slam_test_streams PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slam_test_streams PUBLIC slam_stream)
add_library(slam_test_support STATIC doctest_main.cpp support.cpp rewrite.cpp)
target_link_libraries(slam_test_support PUBLIC slam_test_streams doctest::doctest)
target_include_directories(slam_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(slam_test_support PUBLIC SLAMFUSE_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
                           SLAMFUSE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# A helper binary for end-to-end tests and benchmarks: writes sample streams, forwards, scans.
add_executable(stream-fixture stream_fixture.cpp)
target_link_libraries(stream-fixture PRIVATE slam_cli slam_test_streams)

# slamfuse_add_tests(NAME sources... [LIBS libs...]): a doctest executable whose cases CTest runs one by one;
# a case whose dataset slice is absent exits 77 (test::data_dir(folder)), which CTest reports as skipped.
function(slamfuse_add_tests name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE slam_test_support ${ARG_LIBS})
  doctest_discover_tests(${name} TEST_PREFIX "${name}:"
                         PROPERTIES ENVIRONMENT "SLAMFUSE_CTEST=1" SKIP_RETURN_CODE 77)
endfunction()
