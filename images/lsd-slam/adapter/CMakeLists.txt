# The lsd-slam adapter, built inside the image against lsd_slam_core (/opt/lsd-slam: liblsdslam.so, its
# sources' headers) and slamfuse's adapter package.
cmake_minimum_required(VERSION 3.25)
project(lsd_slam_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(slamfuse 0.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS thread system)
set(LSD_SLAM_SOURCE /opt/lsd-slam CACHE PATH "the patched lsd_slam_core tree")
set(G2O_ROOT /opt/g2o CACHE PATH "ORB-SLAM2's Thirdparty/g2o, built")
add_executable(lsd-slam-adapter lsd_slam_adapter.cpp headless_display.cpp)
target_compile_options(lsd-slam-adapter PRIVATE -Wall -Wextra -msse4.1)
target_compile_definitions(lsd-slam-adapter PRIVATE ENABLE_SSE)
target_include_directories(lsd-slam-adapter SYSTEM PRIVATE ${LSD_SLAM_SOURCE}/src ${LSD_SLAM_SOURCE}/thirdparty/Sophus
                           ${G2O_ROOT})
target_link_libraries(lsd-slam-adapter PRIVATE slamfuse::adapter ${LSD_SLAM_SOURCE}/lib/liblsdslam.so
                      ${G2O_ROOT}/lib/libg2o.so ${OpenCV_LIBS} Boost::thread Boost::system Eigen3::Eigen)
