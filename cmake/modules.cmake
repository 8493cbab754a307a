# slamfuse_add_module(NAME SOURCES...): a shared module `slamfuse-NAME.so` (lib/modules/modules.hpp) in
# build/lib/slamfuse, which programs load on first use. Its code is its own: link it with
# position-independent static libraries only (their code is copied in), never with a tool's.
set(SLAMFUSE_MODULE_DIR ${CMAKE_BINARY_DIR}/lib/slamfuse)
function(slamfuse_add_module name)
  add_library(slamfuse-${name} MODULE ${ARGN})
  set_target_properties(slamfuse-${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${SLAMFUSE_MODULE_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  # Under the fuzzing build's sanitizers a module leaves their runtime's symbols to the program.
  if(NOT SLAMFUSE_FUZZ)
    target_link_options(slamfuse-${name} PRIVATE -Wl,--no-undefined)
  endif()
endfunction()
# A program (or library) that loads module NAME at run time: build the module with it.
function(slamfuse_uses_module target name)
  if(TARGET slamfuse-${name})
    add_dependencies(${target} slamfuse-${name})
  endif()
endfunction()
