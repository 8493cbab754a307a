find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
add_library(slam_fuzz STATIC
  catalogue.cpp config.cpp selection.cpp camera.cpp depth.cpp lidar.cpp imu.cpp fuzzer.cpp)
target_link_libraries(slam_fuzz PUBLIC slam_stream opencv_core opencv_imgproc opencv_imgcodecs
                      PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(slam_fuzz PUBLIC ${OpenCV_INCLUDE_DIRS})
