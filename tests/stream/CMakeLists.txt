slamfuse_add_tests(test_stream test_crc32c.cpp test_sha256.cpp test_roundtrip.cpp test_faults.cpp test_layout.cpp test_stage.cpp
                   test_frame_count.cpp
                   LIBS slam_stream)
# Compressed streams: the writer and both reader paths against the system tools and reference_compressed.py.
slamfuse_add_tests(test_stream_compression test_compression.cpp LIBS slam_stream)
# ... and through the real tools (test_compressed_tools.sh).
add_test(NAME stream:compressed-tools
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_compressed_tools.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(stream:compressed-tools PROPERTIES TIMEOUT 120)
# Encoded images (PNG/JPEG payloads, stream 1.1): files made with OpenCV's encoder, both reader paths.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
slamfuse_add_tests(test_stream_encoded test_encoded.cpp LIBS slam_stream opencv_core opencv_imgcodecs opencv_imgproc)
target_include_directories(test_stream_encoded PRIVATE ${OpenCV_INCLUDE_DIRS})
# ... and through the real tools on the TUM slice (test_encoded_tools.sh; skipped, 77, without it).
add_test(NAME stream:encoded-tools
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_encoded_tools.sh ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(stream:encoded-tools PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
