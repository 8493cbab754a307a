// The module slamfuse-image-codec.so: image files through OpenCV's imgcodecs (image_codec.hpp).
#include "stream/image_codec.hpp"

#include "modules/modules.hpp"
#include "stream/opencv.hpp"
#include "stream/png_chunks.hpp"

#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace slamfuse::stream {

namespace {

/// The decoded image, or empty with `failure` set (kept by the caller's DecodedImage: the table returns C
/// strings, and no thread_local here: LeakSanitizer's exit scan crashes on a dlopen()ed module's TLS).
cv::Mat read(std::span<const std::byte> file, int flags, std::string& failure) {
    failure = "unreadable image";
    if (file.empty()) return {};
    if (is_png(file))
        if (const auto error = png_chunk_error(file)) {
            failure = "corrupt PNG: " + *error;
            return {};
        }
    try {
        const cv::Mat bytes(1, static_cast<int>(file.size()), CV_8U, const_cast<std::byte*>(file.data()));
        return cv::imdecode(bytes, flags);
    } catch (const cv::Exception&) {
        return {};
    }
}

void take(const cv::Mat& mat, PixelFormat format, DecodedImage& out) {
    out.width = static_cast<std::uint32_t>(mat.cols);
    out.height = static_cast<std::uint32_t>(mat.rows);
    out.format = format;
    const std::size_t row = mat.cols * mat.elemSize();
    out.pixels.resize(row * mat.rows);
    for (int y = 0; y < mat.rows; ++y)
        std::memcpy(out.pixels.data() + row * y, mat.ptr(y), row);
}

const char* decode(std::span<const std::byte> file, PixelFormat format, DecodedImage& out) {
    if (format == PixelFormat::Depth32F) return "depth32f pixels have no image file form";
    const bool sixteen = format == PixelFormat::Depth16 || format == PixelFormat::Mono16;
    const int flags = sixteen                        ? cv::IMREAD_ANYDEPTH
                      : format == PixelFormat::Mono8 ? cv::IMREAD_GRAYSCALE
                                                     : cv::IMREAD_COLOR;
    cv::Mat mat = read(file, flags, out.failure);
    if (mat.empty()) return out.failure.c_str();
    if (sixteen && mat.type() != CV_16UC1) return "expected a 16-bit single-channel image";
    if (format == PixelFormat::Rgb8) cv::cvtColor(mat, mat, cv::COLOR_BGR2RGB);
    take(mat, format, out);
    return nullptr;
}

const char* decode_any(std::span<const std::byte> file, DecodedImage& out) {
    cv::Mat mat = read(file, cv::IMREAD_UNCHANGED, out.failure);
    if (mat.empty()) return out.failure.c_str();
    if (mat.depth() == CV_16U) {
        if (mat.channels() != 1) cv::cvtColor(mat, mat, cv::COLOR_BGR2GRAY);
        take(mat, PixelFormat::Mono16, out);
    } else if (mat.channels() == 1) {
        take(mat, PixelFormat::Mono8, out);
    } else {
        cv::Mat rgb;
        cv::cvtColor(mat, rgb, mat.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_BGR2RGB);
        take(rgb, PixelFormat::Rgb8, out);
    }
    return nullptr;
}

const char* encode_png(const Image& image, std::vector<unsigned char>& png) {
    cv::Mat mat = as_mat(image);
    cv::Mat out;
    if (image.format == PixelFormat::Rgb8)
        cv::cvtColor(mat, out, cv::COLOR_RGB2BGR);
    else if (image.format == PixelFormat::Depth32F)
        mat.convertTo(out, CV_16UC1, 1000.0); // mm
    else
        out = mat;
    return cv::imencode(".png", out, png) ? nullptr : "cannot encode PNG";
}

const ImageCodecModule kModule{decode, decode_any, encode_png};

} // namespace

} // namespace slamfuse::stream

SLAMFUSE_MODULE(slamfuse::stream::kModule)
