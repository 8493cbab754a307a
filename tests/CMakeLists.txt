find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

add_subdirectory(support)

# Each folder mirrors one concern of lib/ (or e2e/ for the tools) and declares its own test targets.
file(GLOB SLAMFUSE_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SLAMFUSE_TEST_DIRS})
  get_filename_component(name ${dir} NAME)
  if(NOT name STREQUAL "support" AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
