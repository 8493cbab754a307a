#include "datasets/common/image_file.hpp"

#include "datasets/common/text.hpp"
#include "stream/opencv.hpp"
#include "stream/output_file.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <system_error>
#include <vector>

namespace slamfuse::datasets {
namespace {

cv::Mat decode(const std::string& path, stream::PixelFormat format) {
    require_file(path, "image");
    const bool sixteen = format == stream::PixelFormat::Depth16 || format == stream::PixelFormat::Mono16;
    const int flags = sixteen                                ? cv::IMREAD_ANYDEPTH
                      : format == stream::PixelFormat::Mono8 ? cv::IMREAD_GRAYSCALE
                                                             : cv::IMREAD_COLOR;
    cv::Mat mat;
    try {
        mat = cv::imread(path, flags);
    } catch (const cv::Exception&) {
        mat.release();
    }
    if (mat.empty()) throw DatasetError(path + ": unreadable image");
    if (sixteen && mat.type() != CV_16UC1)
        throw DatasetError(path + ": expected a 16-bit single-channel image");
    if (format == stream::PixelFormat::Rgb8) cv::cvtColor(mat, mat, cv::COLOR_BGR2RGB);
    return mat;
}

} // namespace

ImageShape probe_image_any(const std::string& path) {
    require_file(path, "image");
    cv::Mat mat;
    try {
        mat = cv::imread(path, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
        mat.release();
    }
    if (mat.empty()) throw DatasetError(path + ": unreadable image");
    const stream::PixelFormat f = mat.depth() == CV_16U ? stream::PixelFormat::Mono16
                                  : mat.channels() == 1 ? stream::PixelFormat::Mono8
                                                        : stream::PixelFormat::Rgb8;
    return {static_cast<std::uint32_t>(mat.cols), static_cast<std::uint32_t>(mat.rows), f};
}

ImageShape probe_image(const std::string& path, stream::PixelFormat format) {
    const cv::Mat mat = decode(path, format);
    return {static_cast<std::uint32_t>(mat.cols), static_cast<std::uint32_t>(mat.rows), format};
}

void write_image_file(stream::Writer& writer, stream::RecordType type, const stream::RecordMeta& meta,
                      const std::string& path, const ImageShape& expected, double depth_scale) {
    const cv::Mat mat = decode(path, expected.format);
    if (static_cast<std::uint32_t>(mat.cols) != expected.width ||
        static_cast<std::uint32_t>(mat.rows) != expected.height)
        throw DatasetError(path + ": image is " + std::to_string(mat.cols) + "x" + std::to_string(mat.rows) +
                           ", the sequence's images are " + std::to_string(expected.width) + "x" +
                           std::to_string(expected.height));
    writer.write(type, meta, stream::encode(stream::as_image(mat, expected.format, depth_scale)));
}

void write_png(const std::string& path, const stream::Image& image) {
    cv::Mat mat = stream::as_mat(image);
    cv::Mat out;
    if (image.format == stream::PixelFormat::Rgb8)
        cv::cvtColor(mat, out, cv::COLOR_RGB2BGR);
    else if (image.format == stream::PixelFormat::Depth32F)
        mat.convertTo(out, CV_16UC1, 1000.0); // mm
    else
        out = mat;
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", out, png)) throw DatasetError(path + ": cannot encode PNG");
    try {
        stream::write_file(path, {reinterpret_cast<const char*>(png.data()), png.size()});
    } catch (const std::system_error& e) {
        throw DatasetError(e.what());
    }
}

} // namespace slamfuse::datasets
