find_package(nlohmann_json 3 REQUIRED)
add_library(slam_stream STATIC
  crc32c.cpp enums.cpp format.cpp records_binary.cpp records_json.cpp reader.cpp source.cpp writer.cpp
  stage.cpp summary.cpp output_file.cpp sha256.cpp frame_count.cpp compression.cpp image_header.cpp pixels.cpp)
target_link_libraries(slam_stream PRIVATE nlohmann_json::nlohmann_json PUBLIC slam_modules)
set_target_properties(slam_stream PROPERTIES POSITION_INDEPENDENT_CODE ON) # linked into algorithm modules
# The codecs only in the module slamfuse-compression.so (compression.hpp), loaded on the first compressed
# input or output, so that a tool on plain streams loads none of their libraries. An adapter-only build
# (cmake -DSLAMFUSE_ADAPTER_ONLY=ON) has no compressed streams.
if(NOT SLAMFUSE_ADAPTER_ONLY)
  find_package(Boost 1.74 REQUIRED COMPONENTS iostreams)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(COMPRESSION REQUIRED IMPORTED_TARGET zlib liblzma libzstd)
  slamfuse_add_module(compression codecs.cpp)
  target_link_libraries(slamfuse-compression PRIVATE Boost::iostreams PkgConfig::COMPRESSION)
  slamfuse_uses_module(slam_stream compression)
  # OpenCV's image codecs only in the module slamfuse-image-codec.so (image_codec.hpp), loaded on the first
  # image file a reader decodes or the first encoded image record a stage needs pixels of (pixels.hpp).
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
  find_package(ZLIB REQUIRED)
  slamfuse_add_module(image-codec image_codec.cpp png_chunks.cpp)
  target_link_libraries(slamfuse-image-codec PRIVATE opencv_core opencv_imgcodecs opencv_imgproc ZLIB::ZLIB)
  target_include_directories(slamfuse-image-codec PRIVATE ${OpenCV_INCLUDE_DIRS})
  slamfuse_uses_module(slam_stream image-codec)
endif()
