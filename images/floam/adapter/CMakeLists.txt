# The floam adapter, built inside the image: upstream's four ROS-free sources (its catkin CMake is not
# used: it needs ROS for the nodes only), Debian's PCL, Ceres and Eigen, and slamfuse's adapter package.
cmake_minimum_required(VERSION 3.25)
project(floam_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(slamfuse 0.1 REQUIRED)
find_package(PCL REQUIRED COMPONENTS common filters kdtree)
find_package(Ceres REQUIRED)
find_package(Eigen3 REQUIRED)
set(FLOAM_SOURCE "" CACHE PATH "upstream's source folder")
# Upstream's own flags (-O3 -Wall -g in its CMakeLists), its sources as they are.
add_library(floam STATIC ${FLOAM_SOURCE}/src/laserProcessingClass.cpp ${FLOAM_SOURCE}/src/lidar.cpp
                         ${FLOAM_SOURCE}/src/odomEstimationClass.cpp ${FLOAM_SOURCE}/src/lidarOptimization.cpp)
set_target_properties(floam PROPERTIES CXX_STANDARD 14) # upstream's standard (-std=c++14)
target_compile_options(floam PRIVATE -O3 -g)
target_include_directories(floam PUBLIC ${FLOAM_SOURCE}/include ${PCL_INCLUDE_DIRS})
target_link_libraries(floam PUBLIC ${PCL_LIBRARIES} Ceres::ceres Eigen3::Eigen)
add_executable(floam-adapter floam_adapter.cpp)
target_include_directories(floam-adapter PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common/loam-scan)
target_link_libraries(floam-adapter PRIVATE slamfuse::adapter floam)
