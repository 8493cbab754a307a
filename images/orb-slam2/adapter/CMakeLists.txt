# The orb-slam2 adapter, built inside the image against the patched ORB-SLAM2 in /opt/orb-slam2 (its
# libORB_SLAM2, DBoW2 and g2o, and Pangolin, which its viewer classes link) and slamfuse's adapter package.
cmake_minimum_required(VERSION 3.25)
project(orb_slam2_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(slamfuse 0.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d features2d)
find_package(Eigen3 REQUIRED)
find_package(Pangolin REQUIRED)
set(ORB_SLAM2_SOURCE /opt/orb-slam2 CACHE PATH "the built ORB-SLAM2 tree")
add_executable(orb-slam2-adapter orb_slam2_adapter.cpp)
target_compile_options(orb-slam2-adapter PRIVATE -Wall -Wextra)
target_include_directories(orb-slam2-adapter SYSTEM PRIVATE ${ORB_SLAM2_SOURCE} ${ORB_SLAM2_SOURCE}/include)
target_link_libraries(orb-slam2-adapter PRIVATE slamfuse::adapter ${ORB_SLAM2_SOURCE}/lib/libORB_SLAM2.so
                      ${ORB_SLAM2_SOURCE}/Thirdparty/DBoW2/lib/libDBoW2.so
                      ${ORB_SLAM2_SOURCE}/Thirdparty/g2o/lib/libg2o.so ${OpenCV_LIBS} Eigen3::Eigen
                      ${Pangolin_LIBRARIES})
