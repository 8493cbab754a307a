#include "stream/pixels.hpp"

#include "modules/modules.hpp"
#include "stream/error.hpp"

#include <cstring>

namespace slamfuse::stream {

const ImageCodecModule& image_codec() {
    return modules::get<ImageCodecModule>("image-codec");
}

Image pixels(const Image& image, PixelBuffer& buffer, std::uint64_t offset) {
    if (!image.encoded()) return image;
    const std::string what = image.encoding == ImageEncoding::Png ? "PNG" : "JPEG";
    const ImageCodecModule* codec = nullptr;
    try {
        codec = &image_codec();
    } catch (const modules::ModuleError& e) {
        throw StreamError(what + " image payload: cannot load its decoder: " + e.what(), offset);
    }
    const std::span file(reinterpret_cast<const std::byte*>(image.data), image.encoded_size);
    if (const char* error = codec->decode(file, image.format, buffer))
        throw StreamError(
            what + " image payload cannot be decoded to " + to_string(image.format) + ": " + error, offset);
    if (buffer.width != image.width || buffer.height != image.height)
        throw StreamError(what + " image payload decodes to " + std::to_string(buffer.width) + "x" +
                              std::to_string(buffer.height) + ", its sub-header says " +
                              std::to_string(image.width) + "x" + std::to_string(image.height),
                          offset);
    Image out = image;
    out.encoding = ImageEncoding::Raw;
    out.encoded_size = 0;
    out.stride = image.width * bytes_per_pixel(image.format);
    out.data = buffer.pixels.data();
    return out;
}

Image pixels(const Record& record, PixelBuffer& buffer) {
    return pixels(decode<Image>(record), buffer, record.offset);
}

const Record& RawRecords::operator()(const Record& record) {
    if (record.type() != RecordType::Image && record.type() != RecordType::Depth) return record;
    const Image image = decode<Image>(record);
    if (!image.encoded()) return record;
    const Payload raw = encode(pixels(image, pixels_, record.offset));
    payload_.resize(raw.size());
    std::memcpy(payload_.data(), raw.head.data(), raw.head.size());
    std::memcpy(payload_.data() + raw.head.size(), raw.body.data(), raw.body.size());
    record_ = record;
    record_.payload = payload_;
    record_.header.payload_size = payload_.size();
    record_.header.flags &= ~kFlagPayloadCrc; // a fresh payload: its CRC is not the record's
    record_.file_fd = -1;                     // and not in the input file
    record_.file_offset = 0;
    return record_;
}

} // namespace slamfuse::stream
