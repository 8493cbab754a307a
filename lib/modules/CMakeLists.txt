# Loading optional modules (modules.hpp); cmake/modules.cmake declares them (slamfuse_add_module).
add_library(slam_modules STATIC modules.cpp)
set_target_properties(slam_modules PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(slam_modules PRIVATE SLAMFUSE_BUILD_MODULE_DIR="${SLAMFUSE_MODULE_DIR}")
target_link_libraries(slam_modules PUBLIC ${CMAKE_DL_LIBS})
