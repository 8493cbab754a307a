find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
add_library(slam_eval STATIC
  stats.cpp associate.cpp align.cpp errors.cpp kitti.cpp trajectory_eval.cpp summary.cpp report.cpp
  stream_eval.cpp input_metrics.cpp)
target_link_libraries(slam_eval PUBLIC slam_geometry PRIVATE nlohmann_json::nlohmann_json opencv_core opencv_imgproc
                      opencv_features2d)
target_include_directories(slam_eval PRIVATE ${OpenCV_INCLUDE_DIRS})
