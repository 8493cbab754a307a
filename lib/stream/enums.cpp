#include "stream/records.hpp"

#include <cstdio>
#include <stdexcept>

namespace slamfuse::stream {
namespace {

template <class E, std::size_t N>
E parse_enum(const std::string& name, const std::pair<E, const char*> (&table)[N], const char* what) {
    for (const auto& [value, text] : table)
        if (name == text) return value;
    throw std::invalid_argument("unknown " + std::string(what) + " '" + name + "'");
}

template <class E, std::size_t N>
std::string print_enum(E value, const std::pair<E, const char*> (&table)[N]) {
    for (const auto& [v, text] : table)
        if (v == value) return text;
    return "unknown";
}

const std::pair<SensorKind, const char*> kSensorKinds[] = {
    {SensorKind::Camera, "camera"},
    {SensorKind::Depth, "depth"},
    {SensorKind::StereoPair, "stereo-pair"},
    {SensorKind::Lidar, "lidar"},
    {SensorKind::Imu, "imu"},
    {SensorKind::GroundTruth, "ground-truth"},
    {SensorKind::Estimate, "estimate"},
};
const std::pair<PixelFormat, const char*> kPixelFormats[] = {
    {PixelFormat::Mono8, "mono8"}, {PixelFormat::Mono16, "mono16"},   {PixelFormat::Rgb8, "rgb8"},
    {PixelFormat::Bgr8, "bgr8"},   {PixelFormat::Depth16, "depth16"}, {PixelFormat::Depth32F, "depth32f"},
};
const std::pair<ImageEncoding, const char*> kImageEncodings[] = {
    {ImageEncoding::Raw, "raw"}, {ImageEncoding::Png, "png"}, {ImageEncoding::Jpeg, "jpeg"}};
const std::pair<EventKind, const char*> kEventKinds[] = {
    {EventKind::Initialised, "initialised"},
    {EventKind::TrackingLost, "tracking-lost"},
    {EventKind::Relocalised, "relocalised"},
    {EventKind::LoopClosed, "loop-closed"},
    {EventKind::Keyframe, "keyframe"},
    {EventKind::Crashed, "crashed"},
    {EventKind::Timeout, "timeout"},
    {EventKind::Restarted, "restarted"},
    {EventKind::Error, "error"},
};

} // namespace

std::string to_string(SensorKind kind) {
    return print_enum(kind, kSensorKinds);
}
SensorKind sensor_kind_from_string(const std::string& name) {
    return parse_enum(name, kSensorKinds, "sensor kind");
}
std::string to_string(PixelFormat format) {
    return print_enum(format, kPixelFormats);
}
std::string to_string(ImageEncoding encoding) {
    return print_enum(encoding, kImageEncodings);
}
PixelFormat pixel_format_from_string(const std::string& name) {
    return parse_enum(name, kPixelFormats, "pixel format");
}
std::string to_string(EventKind kind) {
    return print_enum(kind, kEventKinds);
}
EventKind event_kind_from_string(const std::string& name) {
    return parse_enum(name, kEventKinds, "event kind");
}

std::string to_string(const Perturbation& p) {
    std::string s = p.kind + "(";
    bool first = true;
    for (const auto& [name, value] : p.params) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s%s=%g", first ? "" : " ", name.c_str(), value);
        s += buf;
        first = false;
    }
    return s + ")";
}

std::uint32_t bytes_per_pixel(PixelFormat format) {
    switch (format) {
    case PixelFormat::Mono8:
        return 1;
    case PixelFormat::Mono16:
    case PixelFormat::Depth16:
        return 2;
    case PixelFormat::Rgb8:
    case PixelFormat::Bgr8:
        return 3;
    case PixelFormat::Depth32F:
        return 4;
    }
    return 0;
}

} // namespace slamfuse::stream
