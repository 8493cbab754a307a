#include "datasets/common/image_file.hpp"

#include "datasets/common/files.hpp"
#include "datasets/common/text.hpp"
#include "modules/modules.hpp"
#include "stream/image_codec.hpp"
#include "stream/image_header.hpp"
#include "stream/output_file.hpp"

#include <stdexcept>
#include <system_error>
#include <vector>

namespace slamfuse::datasets {
namespace {

const stream::ImageCodecModule& codec() {
    try {
        return stream::image_codec();
    } catch (const modules::ModuleError& e) {
        throw DatasetError(e.what());
    }
}

stream::DecodedImage decode(const std::string& path, stream::PixelFormat format) {
    const std::vector<std::byte> file = read_bytes(path, "image");
    stream::DecodedImage image;
    if (const char* error = codec().decode(file, format, image)) throw DatasetError(path + ": " + error);
    return image;
}

void check_size(const std::string& path, std::uint32_t width, std::uint32_t height,
                const ImageShape& expected) {
    if (width != expected.width || height != expected.height)
        throw DatasetError(path + ": image is " + std::to_string(width) + "x" + std::to_string(height) +
                           ", the sequence's images are " + std::to_string(expected.width) + "x" +
                           std::to_string(expected.height));
}

} // namespace

bool write_encoded_image(ConvertContext& out, stream::RecordType type, const stream::RecordMeta& meta,
                         const std::string& path, std::span<const std::byte> file, const ImageShape& expected,
                         double depth_scale) {
    if (stream::sniff_encoding(file) == stream::ImageEncoding::Raw) return false;
    stream::EncodedHeader h;
    try {
        h = stream::read_encoded_header(file);
    } catch (const std::invalid_argument& e) {
        throw DatasetError(path + ": " + e.what());
    }
    check_size(path, h.width, h.height, expected);
    const bool sixteen =
        expected.format == stream::PixelFormat::Depth16 || expected.format == stream::PixelFormat::Mono16;
    if (sixteen && (h.encoding != stream::ImageEncoding::Png || h.bit_depth != 16 || h.channels != 1))
        throw DatasetError(path + ": expected a 16-bit single-channel image");
    stream::Image view{expected.width,  expected.height, 0,
                       expected.format, depth_scale,     reinterpret_cast<const std::uint8_t*>(file.data())};
    view.encoding = h.encoding;
    view.encoded_size = file.size();
    out.writer.write(type, meta, stream::encode(view));
    return true;
}

ImageShape probe_image_any(const std::string& path) {
    const std::vector<std::byte> file = read_bytes(path, "image");
    stream::DecodedImage image;
    if (const char* error = codec().decode_any(file, image)) throw DatasetError(path + ": " + error);
    return {image.width, image.height, image.format};
}

ImageShape probe_image(const std::string& path, stream::PixelFormat format) {
    const stream::DecodedImage image = decode(path, format);
    return {image.width, image.height, format};
}

void write_image_file(ConvertContext& out, stream::RecordType type, const stream::RecordMeta& meta,
                      const std::string& path, const ImageShape& expected, double depth_scale) {
    if (out.keep_encoded &&
        write_encoded_image(out, type, meta, path, read_bytes(path, "image"), expected, depth_scale))
        return;
    const stream::DecodedImage image = decode(path, expected.format);
    check_size(path, image.width, image.height, expected);
    stream::Image view;
    view.width = image.width;
    view.height = image.height;
    view.stride = image.width * stream::bytes_per_pixel(expected.format);
    view.format = expected.format;
    view.depth_scale = depth_scale;
    view.data = image.pixels.data();
    out.writer.write(type, meta, stream::encode(view));
}

void write_png(const std::string& path, const stream::Image& image) {
    std::vector<unsigned char> png;
    if (const char* error = codec().encode_png(image, png)) throw DatasetError(path + ": " + error);
    try {
        stream::write_file(path, {reinterpret_cast<const char*>(png.data()), png.size()});
    } catch (const std::system_error& e) {
        throw DatasetError(e.what());
    }
}

} // namespace slamfuse::datasets
