find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# OpenCV only in the module slamfuse-thumbnails.so (thumbnail_image.hpp), loaded on the first thumbnail.
slamfuse_add_module(thumbnails thumbnail_image.cpp)
target_link_libraries(slamfuse-thumbnails PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(slamfuse-thumbnails PRIVATE ${OpenCV_INCLUDE_DIRS})

add_library(slam_diagnose STATIC
  load_stream.cpp load_csv.cpp thumbnails.cpp correlation.cpp interest.cpp windows.cpp baseline.cpp onset.cpp restart.cpp
  diagnose.cpp run_numbers.cpp plots.cpp thumbnail_files.cpp json.cpp html.cpp write_outputs.cpp)
target_link_libraries(slam_diagnose PUBLIC slam_stream slam_eval PRIVATE slam_plot slam_modules slam_geometry
                      nlohmann_json::nlohmann_json)
slamfuse_uses_module(slam_diagnose thumbnails)
