target_sources(slam_algorithms PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/null.cpp)
