#pragma once
// Image files (PNG, ...) into image/depth records, decoded or kept encoded. OpenCV stays in the module
// stream/image_codec.hpp.
#include "datasets/common/convert.hpp"
#include "stream/records.hpp"
#include "stream/writer.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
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

/// Writes `path` as one image (or depth) record of `expected`'s shape (else DatasetError): decoded, or,
/// with `out.keep_encoded` and a PNG or JPEG file, its bytes as they are (an encoded record, its size read
/// from the file's header without decoding it; a 16-bit format needs a 16-bit one-channel PNG).
void write_image_file(ConvertContext& out, stream::RecordType type, const stream::RecordMeta& meta,
                      const std::string& path, const ImageShape& expected, double depth_scale = 0);

/// An image file's bytes (`path` names them in errors) as an encoded record of `expected`'s shape (else
/// DatasetError), its size read from the header; false, nothing written, when they are neither PNG nor JPEG.
bool write_encoded_image(ConvertContext& out, stream::RecordType type, const stream::RecordMeta& meta,
                         const std::string& path, std::span<const std::byte> file, const ImageShape& expected,
                         double depth_scale = 0);

/// Writes raw pixels (stream::pixels()) to a PNG file (Rgb8 is stored as a colour PNG, Depth16/Mono16 as
/// 16-bit).
void write_png(const std::string& path, const stream::Image& image);

} // namespace slamfuse::datasets
