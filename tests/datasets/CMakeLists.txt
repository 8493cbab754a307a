find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
slamfuse_add_tests(test_datasets
  helpers.cpp test_text_frames.cpp test_kitti.cpp test_tum.cpp test_euroc.cpp test_bad_input.cpp test_synthetic.cpp test_export.cpp test_uzh_fpv.cpp test_extracted.cpp test_pcd.cpp test_keep_encoded.cpp
  LIBS slam_datasets opencv_core opencv_imgcodecs)
target_compile_definitions(test_datasets PRIVATE SLAMFUSE_TEST_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_datasets slam-convert)
target_include_directories(test_datasets PRIVATE ${OpenCV_INCLUDE_DIRS})
