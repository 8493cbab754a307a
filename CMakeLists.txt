cmake_minimum_required(VERSION 3.25)
project(slamfuse VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SLAMFUSE_WERROR "Treat warnings as errors" OFF)
option(SLAMFUSE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SLAMFUSE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SLAMFUSE_TESTS "Build the tests" ON)
option(SLAMFUSE_ADAPTER_ONLY "Build and install only the adapter package (cmake/install.cmake)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the checkout, so that every checkout of the tree shares hits however the build is
  # started (make or cmake --build).
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
                                  ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(SLAMFUSE_WERROR)
  add_compile_options(-Werror)
endif()
if(SLAMFUSE_SANITIZE)
  # Under ASan, Eigen switches its aligned allocation scheme (Eigen/src/Core/util/Memory.h), while
  # Debian's uninstrumented libpcl keeps the other: a cloud reserved inside libpcl and freed by our code
  # (or back) trips "free on address which was not malloc()-ed". glibc's malloc is 16-byte aligned, so
  # telling Eigen so, in every file, keeps one scheme in the whole program.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SLAMFUSE_FUZZ)
  # Every library the fuzz targets link is instrumented for libFuzzer's coverage and checked by ASan and
  # UBSan; a UBSan report aborts, so libFuzzer counts it as a crash (fuzz/CMakeLists.txt, docs/benchmarks.md).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Each program records only the shared libraries it calls (a library linked for one reader is no load
# cost for a tool that never reads that format); the heavy readers are modules (cmake/modules.cmake).
add_link_options(-Wl,--as-needed)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(cmake/modules.cmake)
set(SLAMFUSE_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Default folder of the real dataset slices (SLAM_DATA overrides at run time)")

configure_file(lib/version.hpp.in ${CMAKE_BINARY_DIR}/generated/slamfuse/version.hpp @ONLY)
include_directories(${CMAKE_SOURCE_DIR}/lib ${CMAKE_BINARY_DIR}/generated)

# Every folder of lib/, tools/ and tests/ with a CMakeLists.txt is one concern; it declares its own
# targets. SLAMFUSE_ONLY (a list of folder names) limits the build to those folders.
set(SLAMFUSE_ONLY "" CACHE STRING "Build only these folders of lib/, tools/ and tests/ (empty: all)")
function(slamfuse_add_folders parent)
  file(GLOB dirs LIST_DIRECTORIES true ${parent}/*)
  foreach(dir ${dirs})
    get_filename_component(name ${dir} NAME)
    if(EXISTS ${dir}/CMakeLists.txt AND (NOT SLAMFUSE_ONLY OR name IN_LIST SLAMFUSE_ONLY OR name STREQUAL "support"
       OR name STREQUAL "modules"))
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()
if(SLAMFUSE_ADAPTER_ONLY)
  set(SLAMFUSE_ONLY errors stream algorithm run)
endif()
slamfuse_add_folders(${CMAKE_SOURCE_DIR}/lib)
if(TARGET slam_adapter)
  include(cmake/install.cmake)
endif()
if(SLAMFUSE_ADAPTER_ONLY)
  return()
endif()

if(SLAMFUSE_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

slamfuse_add_folders(${CMAKE_SOURCE_DIR}/tools)

if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(SLAMFUSE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
