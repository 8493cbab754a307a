#pragma once
// Decoding image files (PNG, ...) into image/depth records. OpenCV stays inside image_file.cpp.
#include "stream/records.hpp"
#include "stream/writer.hpp"

#include <cstdint>
#include <string>

namespace slamfuse::datasets {

struct ImageShape {
    std::uint32_t width = 0, height = 0;
    stream::PixelFormat format = stream::PixelFormat::Mono8;
};

/// Decodes `path` and checks it has the expected pixel format (Mono8, Rgb8 from a colour file, Depth16
/// from a 16-bit file). Throws DatasetError naming the file when it is missing or unreadable.
ImageShape probe_image(const std::string& path, stream::PixelFormat format);

/// Decodes `path` and takes its format from the file: Mono8 (8-bit gray), Rgb8 (colour), Mono16 (16-bit).
ImageShape probe_image_any(const std::string& path);

/// Decodes `path` and writes it as one image (or depth) record; the shape must equal `expected`.
void write_image_file(stream::Writer& writer, stream::RecordType type, const stream::RecordMeta& meta,
                      const std::string& path, const ImageShape& expected, double depth_scale = 0);

/// Writes pixels to a PNG file (Rgb8 is stored as a colour PNG, Depth16/Mono16 as 16-bit).
void write_png(const std::string& path, const stream::Image& image);

} // namespace slamfuse::datasets
