# The include rules of docs/architecture.md, checked over lib/.
add_test(NAME architecture-layers COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers.py ${CMAKE_SOURCE_DIR})
