find_package(nlohmann_json 3 REQUIRED)
add_library(slam_stream STATIC
  crc32c.cpp enums.cpp format.cpp records_binary.cpp records_json.cpp reader.cpp source.cpp writer.cpp
  stage.cpp summary.cpp output_file.cpp sha256.cpp frame_count.cpp)
target_link_libraries(slam_stream PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(slam_stream PROPERTIES POSITION_INDEPENDENT_CODE ON) # linked into algorithm modules
