# Built-in algorithms. Every algorithm folder's CMakeLists.txt adds its sources to ${SLAMFUSE_ALGORITHM_TARGET}
# (target_sources), its libraries (target_link_libraries) and names what it registers
# (slamfuse_algorithm_names); each registration .cpp registers itself with SLAMFUSE_REGISTER_ALGORITHM.
# A family folder (lidar/, camera/) holds the front end its algorithm folders share, and those folders;
# its own CMakeLists.txt adds the front end, which is built when any of its algorithms is.
# SLAMFUSE_ALGORITHMS limits the build to the named algorithm folders (e.g. "null;gt" or "kiss;loam");
# empty builds every one.
#
# Targets (docs/architecture.md, "Build targets"): null and gt are slam_algorithms_builtin, linked into the
# programs that run algorithms; every other algorithm folder is a module slamfuse-algorithms-FOLDER.so
# (lib/modules: its objects and its family's front end) that slam-run and slam-adapter load on the first
# use of one of its algorithms, or for --list (algorithm_modules.cpp, generated below, names what each
# module registers: lib/algorithm/registry.hpp). slam_algorithms links every algorithm in directly (the
# tests). Every piece is an OBJECT library (position-independent, so the modules reuse its objects): an
# executable or module linking it keeps every registration.
set(SLAMFUSE_ALGORITHMS "" CACHE STRING "Algorithm folders of lib/algorithms/ to build (empty: all)")

function(slamfuse_algorithm_selected dir out)
  get_filename_component(name ${dir} NAME)
  if(NOT SLAMFUSE_ALGORITHMS OR name IN_LIST SLAMFUSE_ALGORITHMS)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

# In an algorithm folder: the algorithm names its registrations use.
function(slamfuse_algorithm_names)
  set_property(GLOBAL APPEND PROPERTY SLAMFUSE_NAMES_${SLAMFUSE_ALGORITHM_TARGET} ${ARGN})
endfunction()

function(slamfuse_algorithm_target target)
  add_library(${target} OBJECT)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${target} PUBLIC slam_algorithm)
endfunction()

slamfuse_algorithm_target(slam_algorithms_builtin)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/algorithms_all.cpp CONTENT "// Every algorithm: the objects this archive links.\n")
add_library(slam_algorithms_all STATIC ${CMAKE_CURRENT_BINARY_DIR}/algorithms_all.cpp)
target_link_libraries(slam_algorithms_all PUBLIC slam_algorithms_builtin)
set(module_table "")

file(GLOB SLAMFUSE_ALGORITHM_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SLAMFUSE_ALGORITHM_DIRS})
  if(NOT EXISTS ${dir}/CMakeLists.txt)
    continue()
  endif()
  get_filename_component(family ${dir} NAME)
  file(GLOB member_lists ${dir}/*/CMakeLists.txt)
  if(NOT member_lists) # a light algorithm of its own: built in
    slamfuse_algorithm_selected(${dir} selected)
    if(selected)
      set(SLAMFUSE_ALGORITHM_TARGET slam_algorithms_builtin)
      add_subdirectory(${dir})
    endif()
    continue()
  endif()
  set(members "")
  foreach(list ${member_lists})
    get_filename_component(member ${list} DIRECTORY)
    slamfuse_algorithm_selected(${member} selected)
    if(selected)
      list(APPEND members ${member})
    endif()
  endforeach()
  if(NOT members)
    continue()
  endif()
  set(front slam_algorithms_${family})
  slamfuse_algorithm_target(${front})
  set(SLAMFUSE_ALGORITHM_TARGET ${front})
  add_subdirectory(${dir})
  target_link_libraries(slam_algorithms_all PUBLIC ${front})
  foreach(member ${members})
    get_filename_component(name ${member} NAME)
    set(SLAMFUSE_ALGORITHM_TARGET slam_algorithms_${name})
    slamfuse_algorithm_target(${SLAMFUSE_ALGORITHM_TARGET})
    target_link_libraries(${SLAMFUSE_ALGORITHM_TARGET} PUBLIC ${front})
    add_subdirectory(${member})
    target_link_libraries(slam_algorithms_all PUBLIC ${SLAMFUSE_ALGORITHM_TARGET})
    slamfuse_add_module(algorithms-${name} ${CMAKE_CURRENT_SOURCE_DIR}/module.cpp)
    target_link_libraries(slamfuse-algorithms-${name} PRIVATE ${SLAMFUSE_ALGORITHM_TARGET} ${front} slam_modules)
    list(APPEND SLAMFUSE_ALGORITHM_MODULE_TARGETS slamfuse-algorithms-${name})
    get_property(names GLOBAL PROPERTY SLAMFUSE_NAMES_${SLAMFUSE_ALGORITHM_TARGET})
    if(NOT names)
      message(FATAL_ERROR "${member}/CMakeLists.txt names no algorithm (slamfuse_algorithm_names)")
    endif()
    list(JOIN names "\", \"" quoted)
    string(APPEND module_table "SLAMFUSE_ALGORITHM_MODULE(\"algorithms-${name}\", {\"${quoted}\"});\n")
  endforeach()
endforeach()
set(SLAMFUSE_ALGORITHM_MODULE_TARGETS ${SLAMFUSE_ALGORITHM_MODULE_TARGETS} PARENT_SCOPE)

# Every algorithm in process (the tests).
add_library(slam_algorithms INTERFACE)
target_link_libraries(slam_algorithms INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,slam_algorithms_all>")

# What slam-run and slam-adapter link (directly: the objects of an OBJECT library reach only its direct
# consumers): slam_algorithms_builtin and slam_algorithm_modules, the table of modules (built with it).
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/algorithm_modules.cpp CONTENT
  "// Generated by lib/algorithms/CMakeLists.txt: the algorithm modules and what each registers.\n#include \"algorithm/registry.hpp\"\n\n${module_table}")
slamfuse_algorithm_target(slam_algorithm_modules)
target_sources(slam_algorithm_modules PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/algorithm_modules.cpp)
if(SLAMFUSE_ALGORITHM_MODULE_TARGETS)
  add_dependencies(slam_algorithm_modules ${SLAMFUSE_ALGORITHM_MODULE_TARGETS})
endif()
