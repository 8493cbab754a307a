find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(JPEG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The config parser alone (both formats, the catalogue it checks against): no OpenCV, so the libFuzzer
# target on it (fuzz/) builds without the perturbations.
add_library(slam_fuzz_config STATIC catalogue.cpp config.cpp json_checks.cpp slamfuse_format.cpp)
target_link_libraries(slam_fuzz_config PRIVATE nlohmann_json::nlohmann_json)
# Image and depth perturbations (OpenCV, libjpeg): the static library the tests call directly, and the
# module slamfuse-image-perturbations.so (images.hpp) the fuzzer loads on the first perturbed image.
# No opencv_imgcodecs here: it drags in ~120 shared libraries and half a second of start-up.
add_library(slam_fuzz_images STATIC camera.cpp jpeg.cpp depth.cpp)
set_target_properties(slam_fuzz_images PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(slam_fuzz_images PUBLIC opencv_core opencv_imgproc PRIVATE JPEG::JPEG)
target_include_directories(slam_fuzz_images PUBLIC ${OpenCV_INCLUDE_DIRS})
slamfuse_add_module(image-perturbations images.cpp)
target_link_libraries(slamfuse-image-perturbations PRIVATE slam_fuzz_images)

add_library(slam_fuzz STATIC schema.cpp selection.cpp lidar.cpp imu.cpp image_module.cpp fuzzer.cpp)
target_link_libraries(slam_fuzz PUBLIC slam_fuzz_config slam_stream PRIVATE slam_modules nlohmann_json::nlohmann_json)
slamfuse_uses_module(slam_fuzz image-perturbations)
