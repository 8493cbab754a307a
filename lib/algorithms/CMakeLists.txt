# Built-in algorithms, one folder each. Every folder's CMakeLists.txt adds its sources to slam_algorithms
# (target_sources) and its libraries (target_link_libraries); each .cpp registers itself with
# SLAMFUSE_REGISTER_ALGORITHM. slam_algorithms is an OBJECT library, so an executable linking it directly
# keeps every registration (a static archive would drop the unreferenced ones).
add_library(slam_algorithms OBJECT)
target_link_libraries(slam_algorithms PUBLIC slam_run)
file(GLOB SLAMFUSE_ALGORITHM_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SLAMFUSE_ALGORITHM_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
