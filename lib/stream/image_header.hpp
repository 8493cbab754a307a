#pragma once
// The headers of PNG and JPEG files, read without decoding them (no OpenCV): what an encoded image
// record's payload says of itself, checked against its sub-header.
#include "stream/records.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

namespace slamfuse::stream {

/// What a PNG's IHDR or a JPEG's start-of-frame says.
struct EncodedHeader {
    ImageEncoding encoding = ImageEncoding::Raw;
    std::uint32_t width = 0, height = 0;
    int bit_depth = 0; // bits per sample: PNG 1, 2, 4, 8 or 16; JPEG 8 or 12
    int channels = 0;  // samples per pixel once decoded: PNG gray 1, gray+alpha 2, RGB/palette 3, RGBA 4
};

/// Png or Jpeg by the file's signature (PNG `89 50 4E 47 0D 0A 1A 0A`, JPEG `FF D8 FF`), else Raw.
ImageEncoding sniff_encoding(std::span<const std::byte> file);

/// The header of a PNG or JPEG file. Throws std::invalid_argument saying what is wrong (neither
/// signature, a cut or malformed header, a JPEG whose height comes later in a DNL marker).
EncodedHeader read_encoded_header(std::span<const std::byte> file);

} // namespace slamfuse::stream
