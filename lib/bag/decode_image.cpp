#include "bag/decode.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstring>

namespace slamfuse::bag {

namespace {

std::int64_t stamp(const std_msgs::Header& h) {
    return std::int64_t(h.stamp.sec) * 1000000000 + std::int64_t(h.stamp.nsec);
}

Encoding encoding_of(const std::string& encoding) {
    using P = Encoding;
    if (encoding == "mono8" || encoding == "8UC1") return P::Mono8;
    if (encoding == "rgb8") return P::Rgb8;
    if (encoding == "bgr8" || encoding == "8UC3") return P::Bgr8;
    if (encoding == "mono16") return P::Mono16;
    if (encoding == "16UC1") return P::Depth16;
    if (encoding == "32FC1") return P::Depth32F;
    throw std::invalid_argument("image encoding '" + encoding +
                                "' is not supported (mono8, rgb8, bgr8, mono16, 16UC1, 32FC1)");
}

} // namespace

ImageMessage decode_image(const sensor_msgs::Image& m) {
    ImageMessage out;
    out.stamp_ns = stamp(m.header);
    out.width = m.width;
    out.height = m.height;
    out.encoding = encoding_of(m.encoding);
    const std::uint32_t bpp = bytes_per_pixel(out.encoding);
    const std::size_t row = std::size_t(m.width) * bpp;
    if (m.step < row || m.data.size() < std::size_t(m.step) * m.height)
        throw std::invalid_argument("image data is shorter than height x step");
    out.pixels.resize(row * m.height);
    for (std::uint32_t r = 0; r < m.height; ++r)
        std::memcpy(out.pixels.data() + r * row, m.data.data() + std::size_t(r) * m.step, row);
    if (m.is_bigendian && bpp > 1) // to little endian, element by element
        for (std::size_t i = 0; i + bpp <= out.pixels.size(); i += bpp)
            std::reverse(out.pixels.begin() + long(i), out.pixels.begin() + long(i + bpp));
    return out;
}

ImageMessage decode_image(const sensor_msgs::CompressedImage& m) {
    const cv::Mat bytes(1, int(m.data.size()), CV_8U, const_cast<std::uint8_t*>(m.data.data()));
    const cv::Mat img = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    if (img.empty()) throw std::invalid_argument("compressed image (" + m.format + ") cannot be decoded");
    ImageMessage out;
    out.stamp_ns = stamp(m.header);
    out.width = std::uint32_t(img.cols);
    out.height = std::uint32_t(img.rows);
    if (img.type() == CV_8UC1)
        out.encoding = Encoding::Mono8;
    else if (img.type() == CV_8UC3)
        out.encoding = Encoding::Bgr8;
    else if (img.type() == CV_16UC1)
        out.encoding = Encoding::Mono16;
    else
        throw std::invalid_argument("compressed image (" + m.format + ") has an unsupported pixel type");
    const std::size_t row = std::size_t(img.cols) * img.elemSize();
    out.pixels.resize(row * std::size_t(img.rows));
    for (int r = 0; r < img.rows; ++r)
        std::memcpy(out.pixels.data() + std::size_t(r) * row, img.ptr(r), row);
    return out;
}

} // namespace slamfuse::bag
