# The kiss-icp adapter, built inside the image: upstream's C++ pipeline (added as a subproject, Debian's
# Eigen, TBB and robin-map, Sophus from its pinned snapshot) and slamfuse's adapter package.
cmake_minimum_required(VERSION 3.25)
project(kiss_icp_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(slamfuse 0.1 REQUIRED)
set(KISS_ICP_SOURCE "" CACHE PATH "upstream's cpp/kiss_icp folder")
add_subdirectory(${KISS_ICP_SOURCE} kiss_icp)
add_executable(kiss-icp-adapter kiss_icp_adapter.cpp)
target_link_libraries(kiss-icp-adapter PRIVATE slamfuse::adapter kiss_icp_pipeline)
install(TARGETS kiss-icp-adapter DESTINATION bin)
