find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d)
# OpenCV only in the module slamfuse-image-metrics.so (image_metrics.hpp), loaded on the first image.
slamfuse_add_module(image-metrics image_metrics.cpp)
target_link_libraries(slamfuse-image-metrics PRIVATE opencv_core opencv_imgproc opencv_features2d)
target_include_directories(slamfuse-image-metrics PRIVATE ${OpenCV_INCLUDE_DIRS})

add_library(slam_eval STATIC
  stats.cpp associate.cpp align.cpp errors.cpp kitti.cpp time_window.cpp projection.cpp subtrajectory.cpp
  trajectory_eval.cpp summary.cpp report.cpp
  stream_eval.cpp input_metrics.cpp compare.cpp)
target_link_libraries(slam_eval PUBLIC slam_geometry PRIVATE slam_modules nlohmann_json::nlohmann_json)
slamfuse_uses_module(slam_eval image-metrics)
