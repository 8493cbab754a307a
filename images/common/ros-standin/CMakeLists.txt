# The ROS stand-in (README.md): libros_standin.so, the one copy of its state, and its headers ahead of the
# system's (Debian's ROS headers: rostime for ros/time.h, the message packages) for the nodes that use it.
# Used by an image's adapter CMakeLists with add_subdirectory(<this folder> ros-standin).
find_package(Boost REQUIRED)
find_library(ROSTIME rostime REQUIRED) # Debian's rostime, behind ros/time.h
add_library(ros_standin SHARED ${CMAKE_CURRENT_SOURCE_DIR}/src/ros_standin.cpp)
target_compile_features(ros_standin PUBLIC cxx_std_17)
target_compile_options(ros_standin PRIVATE -Wall -Wextra -O2)
target_include_directories(ros_standin BEFORE PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ros_standin PUBLIC Boost::boost ${ROSTIME})
install(TARGETS ros_standin LIBRARY DESTINATION lib)

# One ROS node as a shared library of its own: SOURCE (upstream's node file, untouched) with its main renamed
# to ENTRY (a macro on the command line), on the stand-in, exporting ENTRY and the EXPORTS alone (a version
# script), so that the globals the nodes of one program define by the same name stay apart. C++17 (Debian's
# message headers use std::allocator<T>::rebind, gone in C++20; PCL 1.13 wants 14 or later). The caller adds
# upstream's flags, include folders and libraries.
function(ros_standin_node name source entry)
  cmake_parse_arguments(node "" "" "EXPORTS" ${ARGN})
  add_library(${name} SHARED ${source})
  set_target_properties(${name} PROPERTIES CXX_STANDARD 17)
  target_compile_definitions(${name} PRIVATE main=${entry})
  target_link_libraries(${name} PRIVATE ros_standin)
  set(exports "\"${entry}(int, char**)\";")
  foreach(symbol ${node_EXPORTS})
    string(APPEND exports " \"${symbol}\";")
  endforeach()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.map "{ global: extern \"C++\" { ${exports} }; local: *; };\n")
  target_link_options(${name} PRIVATE -Wl,--version-script=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
  install(TARGETS ${name} LIBRARY DESTINATION lib)
endfunction()

# Its own checks (test/standin_test.cpp), run by the image build: `ros_standin_test` exits 1 on a failure.
add_executable(ros_standin_test ${CMAKE_CURRENT_SOURCE_DIR}/test/standin_test.cpp)
set_target_properties(ros_standin_test PROPERTIES CXX_STANDARD 17) # Debian's message headers: no C++20
target_compile_options(ros_standin_test PRIVATE -Wall -Wextra)
target_link_libraries(ros_standin_test PRIVATE ros_standin)
