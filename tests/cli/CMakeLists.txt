slamfuse_add_tests(test_cli test_cli.cpp test_progress_line.cpp LIBS slam_cli)
# Output files with real processes: temporaries, signals, a failed stage, a full standard output.
add_test(NAME cli:outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_outputs.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(cli:outputs PROPERTIES TIMEOUT 60)
# The progress line of real processes on a pseudo-terminal (python's pty): counts, --quiet, files, pipelines.
add_test(NAME cli:progress COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_progress.py ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(cli:progress PROPERTIES TIMEOUT 120)
