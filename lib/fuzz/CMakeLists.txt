find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(JPEG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The config parser alone (both formats, the catalogue it checks against): no OpenCV, so the libFuzzer
# target on it (fuzz/) builds without the perturbations.
add_library(slam_fuzz_config STATIC catalogue.cpp config.cpp json_checks.cpp slamfuse_format.cpp)
target_link_libraries(slam_fuzz_config PRIVATE nlohmann_json::nlohmann_json)
add_library(slam_fuzz STATIC
  schema.cpp selection.cpp camera.cpp jpeg.cpp depth.cpp lidar.cpp imu.cpp fuzzer.cpp)
# No opencv_imgcodecs here: it drags in ~120 shared libraries and half a second of start-up.
target_link_libraries(slam_fuzz PUBLIC slam_fuzz_config slam_stream opencv_core opencv_imgproc
                      PRIVATE JPEG::JPEG nlohmann_json::nlohmann_json)
target_include_directories(slam_fuzz PUBLIC ${OpenCV_INCLUDE_DIRS})
