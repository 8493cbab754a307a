#include "datasets/common/image_file.hpp"

#include "datasets/common/image_codec.hpp"
#include "datasets/common/text.hpp"
#include "modules/modules.hpp"
#include "stream/output_file.hpp"

#include <system_error>
#include <vector>

namespace slamfuse::datasets {
namespace {

const ImageCodecModule& codec() {
    try {
        return modules::get<ImageCodecModule>("image-files");
    } catch (const modules::ModuleError& e) {
        throw DatasetError(e.what());
    }
}

DecodedImage decode(const std::string& path, stream::PixelFormat format) {
    require_file(path, "image");
    DecodedImage image;
    if (const char* error = codec().decode(path, format, image)) throw DatasetError(path + ": " + error);
    return image;
}

} // namespace

ImageShape probe_image_any(const std::string& path) {
    require_file(path, "image");
    DecodedImage image;
    if (const char* error = codec().decode_any(path, image)) throw DatasetError(path + ": " + error);
    return {image.width, image.height, image.format};
}

ImageShape probe_image(const std::string& path, stream::PixelFormat format) {
    const DecodedImage image = decode(path, format);
    return {image.width, image.height, format};
}

void write_image_file(stream::Writer& writer, stream::RecordType type, const stream::RecordMeta& meta,
                      const std::string& path, const ImageShape& expected, double depth_scale) {
    const DecodedImage image = decode(path, expected.format);
    if (image.width != expected.width || image.height != expected.height)
        throw DatasetError(path + ": image is " + std::to_string(image.width) + "x" +
                           std::to_string(image.height) + ", the sequence's images are " +
                           std::to_string(expected.width) + "x" + std::to_string(expected.height));
    stream::Image view;
    view.width = image.width;
    view.height = image.height;
    view.stride = image.width * stream::bytes_per_pixel(expected.format);
    view.format = expected.format;
    view.depth_scale = depth_scale;
    view.data = image.pixels.data();
    writer.write(type, meta, stream::encode(view));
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
