# An adapter built out of tree against the installed slamfuse adapter package: copy this folder, replace
# echo_adapter.cpp with a wrapper around your system, and build it where your system's libraries are
# (e.g. in its container image):
#   cmake -S slamfuse -B slamfuse-build -DSLAMFUSE_ADAPTER_ONLY=ON -DCMAKE_INSTALL_PREFIX=/opt/slamfuse
#   cmake --build slamfuse-build && cmake --install slamfuse-build
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/opt/slamfuse && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(echo_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(slamfuse 0.1 REQUIRED)
add_executable(echo-adapter echo_adapter.cpp)
target_link_libraries(echo-adapter PRIVATE slamfuse::adapter)
