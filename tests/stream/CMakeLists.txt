slamfuse_add_tests(test_stream test_crc32c.cpp test_sha256.cpp test_roundtrip.cpp test_faults.cpp test_layout.cpp test_stage.cpp
                   test_frame_count.cpp
                   LIBS slam_stream)
