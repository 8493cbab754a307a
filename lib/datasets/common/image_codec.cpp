// The module slamfuse-image-files.so: image files through OpenCV's imgcodecs (image_codec.hpp).
#include "datasets/common/image_codec.hpp"
#include "modules/modules.hpp"
#include "stream/opencv.hpp"

#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace slamfuse::datasets {

namespace {

cv::Mat read(const std::string& path, int flags) {
    try {
        return cv::imread(path, flags);
    } catch (const cv::Exception&) {
        return {};
    }
}

void take(const cv::Mat& mat, stream::PixelFormat format, DecodedImage& out) {
    out.width = static_cast<std::uint32_t>(mat.cols);
    out.height = static_cast<std::uint32_t>(mat.rows);
    out.format = format;
    const std::size_t row = mat.cols * mat.elemSize();
    out.pixels.resize(row * mat.rows);
    for (int y = 0; y < mat.rows; ++y)
        std::memcpy(out.pixels.data() + row * y, mat.ptr(y), row);
}

const char* decode(const std::string& path, stream::PixelFormat format, DecodedImage& out) {
    const bool sixteen = format == stream::PixelFormat::Depth16 || format == stream::PixelFormat::Mono16;
    const int flags = sixteen                                ? cv::IMREAD_ANYDEPTH
                      : format == stream::PixelFormat::Mono8 ? cv::IMREAD_GRAYSCALE
                                                             : cv::IMREAD_COLOR;
    cv::Mat mat = read(path, flags);
    if (mat.empty()) return "unreadable image";
    if (sixteen && mat.type() != CV_16UC1) return "expected a 16-bit single-channel image";
    if (format == stream::PixelFormat::Rgb8) cv::cvtColor(mat, mat, cv::COLOR_BGR2RGB);
    take(mat, format, out);
    return nullptr;
}

const char* decode_any(const std::string& path, DecodedImage& out) {
    cv::Mat mat = read(path, cv::IMREAD_UNCHANGED);
    if (mat.empty()) return "unreadable image";
    if (mat.depth() == CV_16U) {
        if (mat.channels() != 1) cv::cvtColor(mat, mat, cv::COLOR_BGR2GRAY);
        take(mat, stream::PixelFormat::Mono16, out);
    } else if (mat.channels() == 1) {
        take(mat, stream::PixelFormat::Mono8, out);
    } else {
        cv::Mat rgb;
        cv::cvtColor(mat, rgb, mat.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
        take(rgb, stream::PixelFormat::Rgb8, out);
    }
    return nullptr;
}

const char* encode_png(const stream::Image& image, std::vector<unsigned char>& png) {
    cv::Mat mat = stream::as_mat(image);
    cv::Mat out;
    if (image.format == stream::PixelFormat::Rgb8)
        cv::cvtColor(mat, out, cv::COLOR_RGB2BGR);
    else if (image.format == stream::PixelFormat::Depth32F)
        mat.convertTo(out, CV_16UC1, 1000.0); // mm
    else
        out = mat;
    return cv::imencode(".png", out, png) ? nullptr : "cannot encode PNG";
}

const ImageCodecModule kModule{decode, decode_any, encode_png};

} // namespace

} // namespace slamfuse::datasets

SLAMFUSE_MODULE(slamfuse::datasets::kModule)
