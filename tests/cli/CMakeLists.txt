slamfuse_add_tests(test_cli test_cli.cpp LIBS slam_cli)
