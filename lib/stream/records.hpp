#pragma once
// Typed payloads of every known record type, and their encodings.
// Metadata records (stream info, sensors, provenance, perturbation, event, metric) are JSON text;
// data records are fixed binary layouts, so that a mapped payload can be used in place.
#include "stream/format.hpp"

#include <cstddef>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace slamfuse::stream {

struct Record; // reader.hpp

/// Rigid transform as translation and unit quaternion (x, y, z, w; Hamilton), e.g. T_world_sensor.
struct Pose {
    std::array<double, 3> t{0, 0, 0};
    std::array<double, 4> q{0, 0, 0, 1};
    bool operator==(const Pose&) const = default;
};

struct StreamInfo {
    std::string dataset;  // "kitti", "tum", "synthetic", ...
    std::string sequence; // "2011_09_26_drive_0013_sync", "fr3/teddy", ...
    std::string source;   // where it was read from
    std::map<std::string, std::string> extra;
    bool operator==(const StreamInfo&) const = default;
};

enum class SensorKind { Camera, Depth, StereoPair, Lidar, Imu, GroundTruth, Estimate };
std::string to_string(SensorKind kind);
SensorKind sensor_kind_from_string(const std::string& name); // throws std::invalid_argument

enum class PixelFormat : std::uint32_t {
    Mono8 = 1,
    Mono16 = 2,
    Rgb8 = 3,
    Bgr8 = 4,
    Depth16 = 5,
    Depth32F = 6
};
std::string to_string(PixelFormat format);
PixelFormat pixel_format_from_string(const std::string& name);
std::uint32_t bytes_per_pixel(PixelFormat format);

/// Description of one sensor; comes before any data record of that sensor id.
/// Fields that do not apply to a kind stay at their defaults.
struct SensorInfo {
    std::uint16_t id = 0;
    SensorKind kind = SensorKind::Camera;
    std::string name;
    double rate_hz = 0;
    Pose T_body_sensor; // extrinsics: the sensor frame expressed in the body frame
    // Camera and depth.
    std::uint32_t width = 0, height = 0;
    PixelFormat format = PixelFormat::Mono8;
    std::string camera_model;           // "pinhole"
    std::array<double, 4> intrinsics{}; // fx, fy, cx, cy in pixels
    std::string distortion_model;       // "radtan" (k1 k2 p1 p2 [k3]), "equidistant", "none"
    std::vector<double> distortion;
    double depth_scale = 0;             // raw depth units per metre (TUM: 5000)
    std::vector<std::uint16_t> members; // stereo pair: {left, right}; depth: {registered camera}
    // LiDAR.
    std::uint32_t beams = 0;
    double fov_up_deg = 0, fov_down_deg = 0;
    double min_range = 0, max_range = 0;
    // IMU, continuous-time noise densities as in Kalibr / EuRoC sensor.yaml.
    double gyro_noise = 0, gyro_random_walk = 0, accel_noise = 0, accel_random_walk = 0;
    // Ground truth and estimates: whose frame the pose is, and who made it.
    std::string reference; // "body", or a sensor name
    std::string algorithm;
    std::map<std::string, std::string> extra;
    bool operator==(const SensorInfo&) const = default;
};

/// Which stage wrote the stream so far; each stage appends one.
struct Provenance {
    std::string tool;
    std::string version;
    std::vector<std::string> args;
    std::string started_utc;
    bool operator==(const Provenance&) const = default;
};

/// What slam-fuzz applied to the data record of the same sensor and frame.
struct Perturbation {
    std::string rule;
    std::string kind; // "blur", "brightness", "dropout", ...
    std::map<std::string, double> params;
    bool operator==(const Perturbation&) const = default;
};

/// "blur(k=5)", "noise(mean=0 stddev=12)": parameters in name order, %g.
std::string to_string(const Perturbation& perturbation);

enum class EventKind {
    Initialised,
    TrackingLost,
    Relocalised,
    LoopClosed,
    Keyframe,
    Crashed,
    Timeout,
    Restarted,
    Error
};
std::string to_string(EventKind kind);
EventKind event_kind_from_string(const std::string& name);

struct Event {
    EventKind kind = EventKind::Initialised;
    std::string message;
    bool operator==(const Event&) const = default;
};

/// Named per-frame values (slam-eval): ape, rpe, brightness, ...
struct Metric {
    std::vector<std::pair<std::string, double>> values;
    bool operator==(const Metric&) const = default;
};

/// Per-frame cost of the algorithm alone (slam-run).
struct Timing {
    std::int64_t wall_ns = 0;
    std::int64_t cpu_ns = 0;
    std::int64_t transport_ns = 0;   // moving the frame to and from an external process
    std::int64_t peak_rss_bytes = 0; // of the algorithm's process so far
    bool operator==(const Timing&) const = default;
};

struct End {
    std::uint64_t records = 0; // records before this one
    bool operator==(const End&) const = default;
};

/// How an image or depth record holds its pixels (sub-header field `encoding`, from stream version 1.1):
/// rows of raw pixels, or the bytes of a PNG or JPEG file (decoded by stream/pixels.hpp when needed).
enum class ImageEncoding : std::uint32_t { Raw = 0, Png = 1, Jpeg = 2 };
std::string to_string(ImageEncoding encoding); // "raw", "png", "jpeg"

/// Image or depth: a 64-byte sub-header, then rows of `stride` bytes from payload offset 64, or (encoded)
/// the bytes of a PNG/JPEG file of `width` x `height` that decodes to `format`, with stride 0.
/// Decoded, `data` points into the payload (zero copy); for writing, at the caller's pixels or file bytes.
/// Only a raw image's `data` is pixels: stages that need pixels take them from stream::pixels().
struct Image {
    std::uint32_t width = 0, height = 0, stride = 0;
    PixelFormat format = PixelFormat::Mono8;
    double depth_scale = 0; // raw units per metre for Depth16
    const std::uint8_t* data = nullptr;
    ImageEncoding encoding = ImageEncoding::Raw;
    std::size_t encoded_size = 0; // bytes of the PNG/JPEG file at `data` (encoded images only)
    bool encoded() const { return encoding != ImageEncoding::Raw; }
    std::size_t data_size() const { return encoded() ? encoded_size : std::size_t{stride} * height; }
};
struct ImageHeaderWire {
    std::uint32_t width, height, stride, format;
    double depth_scale;
    std::uint32_t encoding; // ImageEncoding; 0 (raw) in every 1.0 stream, where it was reserved
    std::array<unsigned char, 36> reserved;
};
static_assert(sizeof(ImageHeaderWire) == 64);

/// One LiDAR return in the sensor frame; time is seconds relative to the record's stamp.
struct Point {
    float x, y, z, intensity;
    float time;
    std::uint16_t ring;
    std::uint16_t flags;
    bool operator==(const Point&) const = default;
};
static_assert(sizeof(Point) == 24);
struct PointCloud {
    std::span<const Point> points;
};
struct CloudHeaderWire {
    std::uint64_t count;
    std::uint32_t point_size;
    std::array<unsigned char, 52> reserved;
};
static_assert(sizeof(CloudHeaderWire) == 64);

/// IMU samples taken up to the frame the record belongs to: rad/s and m/s^2 in the IMU frame.
struct ImuSample {
    std::int64_t stamp_ns;
    std::array<double, 3> gyro;
    std::array<double, 3> accel;
    bool operator==(const ImuSample&) const = default;
};
static_assert(sizeof(ImuSample) == 56);
struct ImuBatch {
    std::span<const ImuSample> samples;
};
using ImuHeaderWire = CloudHeaderWire; // count, element size

/// Ground-truth or estimated pose T_world_reference at the record's stamp.
inline constexpr std::uint32_t kPoseFinal = 1u << 0; // estimate after global optimisation (end of run)
struct PoseRecord {
    Pose pose;
    std::uint32_t flags = 0;
    bool operator==(const PoseRecord&) const = default;
};
struct PoseWire {
    double t[3];
    double q[4];
    std::uint32_t flags;
    std::uint32_t reserved;
};
static_assert(sizeof(PoseWire) == 64);

/// A payload ready to write: an owned head (JSON text or sub-header) and an optional borrowed body
/// (pixels, points, samples) written after it without a copy.
struct Payload {
    std::vector<std::byte> head;
    std::span<const std::byte> body;
    std::uint64_t size() const { return head.size() + body.size(); }
};

Payload encode(const StreamInfo&);
Payload encode(const SensorInfo&);
Payload encode(const Provenance&);
Payload encode(const Perturbation&);
Payload encode(const Event&);
Payload encode(const Metric&);
Payload encode(const Timing&);
Payload encode(const End&);
Payload encode(const Image&);
Payload encode(const PointCloud&);
Payload encode(const ImuBatch&);
Payload encode(const PoseRecord&);

/// Decoding checks sizes and fields and throws StreamError (with the record's offset) on a bad payload.
/// Views (Image, PointCloud, ImuBatch) point into the record's payload.
template <class T> T decode(const Record& record);

/// The record type each payload struct is written as (Image and PoseRecord need the caller to say).
template <class T> struct RecordTypeOf;
template <> struct RecordTypeOf<StreamInfo> { static constexpr RecordType value = RecordType::StreamInfo; };
template <> struct RecordTypeOf<SensorInfo> { static constexpr RecordType value = RecordType::SensorInfo; };
template <> struct RecordTypeOf<Provenance> { static constexpr RecordType value = RecordType::Provenance; };
template <> struct RecordTypeOf<Perturbation> {
    static constexpr RecordType value = RecordType::Perturbation;
};
template <> struct RecordTypeOf<Event> { static constexpr RecordType value = RecordType::Event; };
template <> struct RecordTypeOf<Metric> { static constexpr RecordType value = RecordType::Metric; };
template <> struct RecordTypeOf<Timing> { static constexpr RecordType value = RecordType::Timing; };
template <> struct RecordTypeOf<PointCloud> { static constexpr RecordType value = RecordType::PointCloud; };
template <> struct RecordTypeOf<ImuBatch> { static constexpr RecordType value = RecordType::Imu; };
template <> struct RecordTypeOf<End> { static constexpr RecordType value = RecordType::End; };

} // namespace slamfuse::stream
