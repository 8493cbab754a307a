find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

# support/ first (it defines slamfuse_add_tests); then each folder, mirroring one concern of lib/
# (or e2e/ for the tools), declares its own test targets.
add_subdirectory(support)
file(GLOB SLAMFUSE_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SLAMFUSE_TEST_DIRS})
  get_filename_component(name ${dir} NAME)
  if(NOT name STREQUAL "support" AND EXISTS ${dir}/CMakeLists.txt
     AND (NOT SLAMFUSE_ONLY OR name IN_LIST SLAMFUSE_ONLY))
    add_subdirectory(${dir})
  endif()
endforeach()
