// Binary payloads: images, depth, point clouds, IMU batches, poses, timing, end.
#include "stream/error.hpp"
#include "stream/image_header.hpp"
#include "stream/reader.hpp"
#include "stream/records.hpp"

#include <cstring>
#include <stdexcept>

namespace slamfuse::stream {
namespace {

template <class Wire> std::vector<std::byte> bytes_of(const Wire& wire) {
    std::vector<std::byte> out(sizeof(Wire));
    std::memcpy(out.data(), &wire, sizeof(Wire));
    return out;
}

template <class Wire> Wire wire_of(const Record& r, const char* what) {
    if (r.payload.size() < sizeof(Wire))
        throw StreamError(std::string(what) + " payload of " + std::to_string(r.payload.size()) +
                              " bytes is shorter than its " + std::to_string(sizeof(Wire)) + "-byte layout",
                          r.offset);
    Wire wire;
    std::memcpy(&wire, r.payload.data(), sizeof(Wire));
    return wire;
}

void expect_type(const Record& r, std::initializer_list<RecordType> types, const char* what) {
    for (auto t : types)
        if (r.type() == t) return;
    throw StreamError("decoding a " + type_name(r.header.type) + " record as " + what, r.offset);
}

bool valid_format(std::uint32_t f) {
    return f >= 1 && f <= 6;
}

template <class Element>
std::span<const Element> elements(const Record& r, const CloudHeaderWire& h, const char* what) {
    if (h.point_size != sizeof(Element))
        throw StreamError(std::string(what) + " element size " + std::to_string(h.point_size) +
                              ", expected " + std::to_string(sizeof(Element)),
                          r.offset);
    const std::uint64_t room = (r.payload.size() - sizeof(CloudHeaderWire)) / sizeof(Element);
    if (h.count != room || sizeof(CloudHeaderWire) + h.count * sizeof(Element) != r.payload.size())
        throw StreamError(std::string(what) + " claims " + std::to_string(h.count) +
                              " elements but the payload holds " + std::to_string(room),
                          r.offset);
    const auto* first = r.payload.data() + sizeof(CloudHeaderWire);
    if (reinterpret_cast<std::uintptr_t>(first) % alignof(Element) != 0)
        throw StreamError(std::string(what) + " payload is misaligned", r.offset);
    return {reinterpret_cast<const Element*>(first), static_cast<std::size_t>(h.count)};
}

/// An encoded image (stream 1.1): stride 0, and a PNG/JPEG file whose own header agrees with the
/// sub-header (read without decoding: stream/pixels.hpp decodes).
Image decode_encoded(const Record& r, const ImageHeaderWire& h, PixelFormat format,
                     const std::uint8_t* data) {
    if (h.encoding > static_cast<std::uint32_t>(ImageEncoding::Jpeg))
        throw StreamError("image has unknown encoding " + std::to_string(h.encoding) +
                              " (this build knows 0 raw, 1 PNG, 2 JPEG)",
                          r.offset);
    const auto encoding = static_cast<ImageEncoding>(h.encoding);
    const std::string what = encoding == ImageEncoding::Png ? "PNG" : "JPEG";
    if (h.stride != 0)
        throw StreamError(what + " image has stride " + std::to_string(h.stride) + ", expected 0", r.offset);
    if (format == PixelFormat::Depth32F)
        throw StreamError(what + " image of pixel format depth32f (no such file exists)", r.offset);
    const auto file = r.payload.subspan(sizeof(ImageHeaderWire));
    if (sniff_encoding(file) != encoding)
        throw StreamError(what + " image payload does not begin with a " + what + " signature", r.offset);
    EncodedHeader e;
    try {
        e = read_encoded_header(file);
    } catch (const std::invalid_argument& error) {
        throw StreamError("image payload: " + std::string(error.what()), r.offset);
    }
    if (e.width != h.width || e.height != h.height)
        throw StreamError(what + " payload is " + std::to_string(e.width) + "x" + std::to_string(e.height) +
                              ", its sub-header says " + std::to_string(h.width) + "x" +
                              std::to_string(h.height),
                          r.offset);
    // As for a raw payload, the pixels must fit the payload cap: a small file never claims a huge buffer.
    const std::uint64_t decoded = std::uint64_t{h.width} * h.height * bytes_per_pixel(format);
    if (decoded > kDefaultMaxPayload)
        throw StreamError(what + " image of " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                              " decodes to " + std::to_string(decoded) + " bytes, above the payload cap of " +
                              std::to_string(kDefaultMaxPayload),
                          r.offset);
    Image image{h.width, h.height, 0, format, h.depth_scale, data};
    image.encoding = encoding;
    image.encoded_size = file.size();
    return image;
}

template <class Element> Payload encode_elements(std::span<const Element> items) {
    CloudHeaderWire h{};
    h.count = items.size();
    h.point_size = sizeof(Element);
    return {bytes_of(h), std::as_bytes(items)};
}

} // namespace

Payload encode(const Image& image) {
    ImageHeaderWire h{};
    h.width = image.width;
    h.height = image.height;
    h.stride = image.stride;
    h.format = static_cast<std::uint32_t>(image.format);
    h.depth_scale = image.depth_scale;
    h.encoding = static_cast<std::uint32_t>(image.encoding);
    if (image.encoded()) h.stride = 0;
    return {bytes_of(h), {reinterpret_cast<const std::byte*>(image.data), image.data_size()}};
}

template <> Image decode<Image>(const Record& r) {
    expect_type(r, {RecordType::Image, RecordType::Depth}, "image");
    const auto h = wire_of<ImageHeaderWire>(r, "image");
    if (!valid_format(h.format))
        throw StreamError("image has unknown pixel format " + std::to_string(h.format), r.offset);
    const auto format = static_cast<PixelFormat>(h.format);
    const auto* data = reinterpret_cast<const std::uint8_t*>(r.payload.data() + sizeof(ImageHeaderWire));
    if (h.encoding != 0) return decode_encoded(r, h, format, data);
    const std::uint64_t row = std::uint64_t{h.width} * bytes_per_pixel(format);
    if (h.stride < row)
        throw StreamError("image stride " + std::to_string(h.stride) + " is less than a row of " +
                              std::to_string(row) + " bytes",
                          r.offset);
    if (sizeof(ImageHeaderWire) + std::uint64_t{h.stride} * h.height != r.payload.size())
        throw StreamError("image of " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                              " (stride " + std::to_string(h.stride) + ") does not fill its " +
                              std::to_string(r.payload.size()) + "-byte payload",
                          r.offset);
    return {h.width, h.height, h.stride, format, h.depth_scale, data};
}

Payload encode(const PointCloud& cloud) {
    return encode_elements(cloud.points);
}
template <> PointCloud decode<PointCloud>(const Record& r) {
    expect_type(r, {RecordType::PointCloud}, "point cloud");
    return {elements<Point>(r, wire_of<CloudHeaderWire>(r, "point cloud"), "point cloud")};
}

Payload encode(const ImuBatch& batch) {
    return encode_elements(batch.samples);
}
template <> ImuBatch decode<ImuBatch>(const Record& r) {
    expect_type(r, {RecordType::Imu}, "imu batch");
    return {elements<ImuSample>(r, wire_of<ImuHeaderWire>(r, "imu batch"), "imu batch")};
}

Payload encode(const PoseRecord& p) {
    PoseWire w{};
    for (int i = 0; i < 3; ++i)
        w.t[i] = p.pose.t[i];
    for (int i = 0; i < 4; ++i)
        w.q[i] = p.pose.q[i];
    w.flags = p.flags;
    return {bytes_of(w), {}};
}
template <> PoseRecord decode<PoseRecord>(const Record& r) {
    expect_type(r, {RecordType::GroundTruthPose, RecordType::EstimatedPose}, "pose");
    const auto w = wire_of<PoseWire>(r, "pose");
    PoseRecord p;
    for (int i = 0; i < 3; ++i)
        p.pose.t[i] = w.t[i];
    for (int i = 0; i < 4; ++i)
        p.pose.q[i] = w.q[i];
    p.flags = w.flags;
    return p;
}

namespace {
struct TimingWire {
    std::int64_t wall_ns, cpu_ns, transport_ns, peak_rss_bytes;
};
struct EndWire {
    std::uint64_t records;
    std::uint64_t reserved[7];
};
} // namespace

Payload encode(const Timing& t) {
    return {bytes_of(TimingWire{t.wall_ns, t.cpu_ns, t.transport_ns, t.peak_rss_bytes}), {}};
}
template <> Timing decode<Timing>(const Record& r) {
    expect_type(r, {RecordType::Timing}, "timing");
    const auto w = wire_of<TimingWire>(r, "timing");
    return {w.wall_ns, w.cpu_ns, w.transport_ns, w.peak_rss_bytes};
}

Payload encode(const End& e) {
    EndWire w{};
    w.records = e.records;
    return {bytes_of(w), {}};
}
template <> End decode<End>(const Record& r) {
    expect_type(r, {RecordType::End}, "end");
    return {wire_of<EndWire>(r, "end").records};
}

} // namespace slamfuse::stream
