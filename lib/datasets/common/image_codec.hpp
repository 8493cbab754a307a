#pragma once
// The boundary to OpenCV's image codecs: the module slamfuse-image-files.so (image_codec.cpp) decodes and
// writes image files, loaded by image_file.cpp on the first image (its dependencies are ~120 libraries).
#include "stream/records.hpp"

#include <string>
#include <vector>

namespace slamfuse::datasets {

/// Decoded pixels: rows of width * bytes_per_pixel(format) bytes, no padding.
struct DecodedImage {
    std::uint32_t width = 0, height = 0;
    stream::PixelFormat format = stream::PixelFormat::Mono8;
    std::vector<std::uint8_t> pixels;
};

/// The table of module "image-files". Each returns nullptr, or what went wrong (no file name).
struct ImageCodecModule {
    /// To `format`: Mono8 (gray), Rgb8 (colour), Mono16/Depth16 (the file must be 16-bit, one channel).
    const char* (*decode)(const std::string& path, stream::PixelFormat format, DecodedImage& out);
    /// Keeping the file's type: Mono8 (8-bit gray), Rgb8 (colour), Mono16 (16-bit).
    const char* (*decode_any)(const std::string& path, DecodedImage& out);
    /// The bytes of a PNG of `image` (Rgb8 as colour, Depth16/Mono16 as 16-bit, Depth32F as 16-bit
    /// millimetres).
    const char* (*encode_png)(const stream::Image& image, std::vector<unsigned char>& png);
};

} // namespace slamfuse::datasets
