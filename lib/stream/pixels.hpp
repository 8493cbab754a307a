#pragma once
// Pixels of image and depth records, the one way every stage that needs them gets them: a raw image is
// used in place, an encoded one (PNG/JPEG, stream 1.1) is decoded once, through the module image-codec
// (loaded on the first encoded image), into a buffer the caller keeps from record to record.
#include "stream/image_codec.hpp"
#include "stream/reader.hpp"
#include "stream/records.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamfuse::stream {

/// Where decoded pixels live: keep one per stream of images (its memory is reused).
using PixelBuffer = DecodedImage;

/// `image` with raw pixels: itself when raw (no copy), else its PNG/JPEG payload decoded to its pixel
/// format into `buffer` (the result points there, valid until `buffer` is used again). Throws StreamError
/// at `offset` when the payload cannot be decoded or decodes to another size than its sub-header says.
Image pixels(const Image& image, PixelBuffer& buffer, std::uint64_t offset);

/// decode<Image>(record), then pixels() of it.
Image pixels(const Record& record, PixelBuffer& buffer);

/// Records with raw pixels, for a consumer that takes whole records (an algorithm): an encoded image or
/// depth record is decoded (pixels()) into a raw record held here, valid until the next call; any other
/// record is handed back as it is.
class RawRecords {
  public:
    const Record& operator()(const Record& record);

  private:
    PixelBuffer pixels_;
    std::vector<std::byte> payload_;
    Record record_;
};

} // namespace slamfuse::stream
