# The vocabulary trainer, built in the image against the patched ORB-SLAM2 in /opt/orb-slam2.
cmake_minimum_required(VERSION 3.25)
project(orb_slam2_vocabulary LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(ORB_SLAM2_SOURCE /opt/orb-slam2 CACHE PATH "the built ORB-SLAM2 tree")
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs features2d)
find_package(Eigen3 REQUIRED)
find_package(Pangolin REQUIRED)
add_executable(train-vocabulary train_vocabulary.cpp)
target_include_directories(train-vocabulary PRIVATE ${ORB_SLAM2_SOURCE} ${ORB_SLAM2_SOURCE}/include)
target_link_libraries(train-vocabulary PRIVATE ${ORB_SLAM2_SOURCE}/lib/libORB_SLAM2.so
                      ${ORB_SLAM2_SOURCE}/Thirdparty/DBoW2/lib/libDBoW2.so ${OpenCV_LIBS} Eigen3::Eigen
                      ${Pangolin_LIBRARIES})
