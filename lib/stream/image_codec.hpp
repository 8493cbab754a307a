#pragma once
// The boundary to OpenCV's image codecs: the module slamfuse-image-codec.so (image_codec.cpp) decodes PNG,
// JPEG and the other files OpenCV reads, from memory, and writes PNG. Loaded on first use (its
// dependencies are ~120 libraries) by the dataset readers (image files), by stream/pixels.hpp (encoded
// image records) and by exports.
#include "stream/records.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace slamfuse::stream {

/// Decoded pixels: rows of width * bytes_per_pixel(format) bytes, no padding.
struct DecodedImage {
    std::uint32_t width = 0, height = 0;
    PixelFormat format = PixelFormat::Mono8;
    std::vector<std::uint8_t> pixels;
    std::string failure; // why the last decode into this failed (what the table's functions return)
};

/// The table of module "image-codec". Each returns nullptr, or what went wrong (no file name).
struct ImageCodecModule {
    /// The bytes of an image file to `format`: Mono8 (gray), Rgb8 or Bgr8 (colour), Mono16/Depth16 (the
    /// file must be 16-bit, one channel). `out`'s buffer is reused.
    const char* (*decode)(std::span<const std::byte> file, PixelFormat format, DecodedImage& out);
    /// Keeping the file's type: Mono8 (8-bit gray), Rgb8 (colour), Mono16 (16-bit).
    const char* (*decode_any)(std::span<const std::byte> file, DecodedImage& out);
    /// The bytes of a PNG of `image` (raw pixels; Rgb8 as colour, Depth16/Mono16 as 16-bit, Depth32F as
    /// 16-bit millimetres).
    const char* (*encode_png)(const Image& image, std::vector<unsigned char>& png);
};

/// The module's table (loads it on first use; throws modules::ModuleError).
const ImageCodecModule& image_codec();

} // namespace slamfuse::stream
