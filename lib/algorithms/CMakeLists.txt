# Built-in algorithms, one folder each. Every folder's CMakeLists.txt adds its sources to slam_algorithms
# (target_sources) and its libraries (target_link_libraries); each .cpp registers itself with
# SLAMFUSE_REGISTER_ALGORITHM. slam_algorithms is an OBJECT library, so an executable linking it directly
# keeps every registration (a static archive would drop the unreferenced ones).
# SLAMFUSE_ALGORITHMS limits the build to the named folders (e.g. "null;gt"); empty builds every one.
set(SLAMFUSE_ALGORITHMS "" CACHE STRING "Algorithm folders of lib/algorithms/ to build (empty: all)")
add_library(slam_algorithms OBJECT)
target_link_libraries(slam_algorithms PUBLIC slam_algorithm)
file(GLOB SLAMFUSE_ALGORITHM_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SLAMFUSE_ALGORITHM_DIRS})
  get_filename_component(algorithm ${dir} NAME)
  if(SLAMFUSE_ALGORITHMS AND NOT algorithm IN_LIST SLAMFUSE_ALGORITHMS)
    continue()
  endif()
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
