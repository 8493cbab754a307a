# Built-in algorithms. Every algorithm folder's CMakeLists.txt adds its sources to slam_algorithms
# (target_sources) and its libraries (target_link_libraries); each registration .cpp registers itself with
# SLAMFUSE_REGISTER_ALGORITHM. slam_algorithms is an OBJECT library, so an executable linking it directly
# keeps every registration (a static archive would drop the unreferenced ones).
# A family folder (lidar/, camera/) holds the front end its algorithm folders share, and those folders;
# its own CMakeLists.txt adds the front end, which is built when any of its algorithms is.
# SLAMFUSE_ALGORITHMS limits the build to the named algorithm folders (e.g. "null;gt" or "kiss;loam");
# empty builds every one.
set(SLAMFUSE_ALGORITHMS "" CACHE STRING "Algorithm folders of lib/algorithms/ to build (empty: all)")
add_library(slam_algorithms OBJECT)
target_link_libraries(slam_algorithms PUBLIC slam_algorithm)

function(slamfuse_algorithm_selected dir out)
  get_filename_component(name ${dir} NAME)
  if(NOT SLAMFUSE_ALGORITHMS OR name IN_LIST SLAMFUSE_ALGORITHMS)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

file(GLOB SLAMFUSE_ALGORITHM_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SLAMFUSE_ALGORITHM_DIRS})
  if(NOT EXISTS ${dir}/CMakeLists.txt)
    continue()
  endif()
  file(GLOB member_lists ${dir}/*/CMakeLists.txt)
  if(member_lists) # a family
    set(members "")
    foreach(list ${member_lists})
      get_filename_component(member ${list} DIRECTORY)
      slamfuse_algorithm_selected(${member} selected)
      if(selected)
        list(APPEND members ${member})
      endif()
    endforeach()
    if(members)
      add_subdirectory(${dir})
      foreach(member ${members})
        add_subdirectory(${member})
      endforeach()
    endif()
  else()
    slamfuse_algorithm_selected(${dir} selected)
    if(selected)
      add_subdirectory(${dir})
    endif()
  endif()
endforeach()
