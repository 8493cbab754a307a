#pragma once
// The on-disk layout of a slamfuse stream (docs/stream-format.md is the spec).
// All integers are little-endian; every struct here is exactly its wire layout.
#include <array>
#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace slamfuse::stream {

static_assert(std::endian::native == std::endian::little, "the stream format is little-endian");

/// PNG-style magic: a high-bit byte, the name, CR LF, ^Z, LF (catches text-mode mangling).
inline constexpr std::array<unsigned char, 8> kMagic{0x89, 'S', 'L', 'F', '\r', '\n', 0x1A, '\n'};
inline constexpr std::uint16_t kVersionMajor = 1;
inline constexpr std::uint16_t kVersionMinor = 1; // 1.1: encoded images (records.hpp)
inline constexpr std::size_t kAlignment = 64;
inline constexpr std::uint64_t kDefaultMaxPayload = std::uint64_t{1} << 30; // 1 GiB

inline constexpr std::uint16_t kNoSensor = 0xFFFF;
inline constexpr std::uint64_t kNoFrame = std::numeric_limits<std::uint64_t>::max();

/// Record types. Bit 15 set = ancillary: a tool that does not know the type passes it through;
/// an unknown type without it (critical) is refused.
enum class RecordType : std::uint32_t {
    StreamInfo = 0x0001,
    SensorInfo = 0x0002,
    End = 0x0003,
    Image = 0x0010,
    Depth = 0x0011,
    PointCloud = 0x0012,
    Imu = 0x0013,
    GroundTruthPose = 0x0014,
    EstimatedPose = 0x0015,
    Perturbation = 0x8001,
    Timing = 0x8002,
    Event = 0x8003,
    Metric = 0x8004,
    Provenance = 0x8005,
};
inline constexpr std::uint32_t kAncillaryBit = 0x8000;

constexpr bool is_ancillary(std::uint32_t type) {
    return (type & kAncillaryBit) != 0;
}
/// Types this version knows how to decode.
bool is_known(std::uint32_t type);
/// Data records belong to a declared sensor and a frame.
bool is_sensor_data(std::uint32_t type);
/// "image", "point-cloud", ... or "unknown-0x1234".
std::string type_name(std::uint32_t type);

struct FileHeader {
    std::array<unsigned char, 8> magic;
    std::uint16_t major;
    std::uint16_t minor;
    std::uint32_t header_size; // 64
    std::uint64_t flags;       // none defined; reserved
    std::array<unsigned char, 36> reserved;
    std::uint32_t crc; // CRC-32C of bytes [0, 60)
};
static_assert(sizeof(FileHeader) == 64);

inline constexpr std::uint32_t kFlagPayloadCrc = 1u << 0;

struct RecordHeader {
    std::uint32_t type;
    std::uint32_t flags;        // kFlagPayloadCrc
    std::uint64_t payload_size; // bytes of payload, without the padding to 64
    std::uint64_t sequence;     // index of the record in this stream, from 0
    std::uint64_t frame_id;     // synchronised frame the record belongs to, or kNoFrame
    std::int64_t stamp_ns;      // sensor time in integer nanoseconds
    std::uint16_t sensor_id;    // declared sensor, or kNoSensor
    std::uint16_t reserved16;
    std::uint32_t payload_crc; // CRC-32C of the payload when kFlagPayloadCrc is set
    std::array<unsigned char, 12> reserved;
    std::uint32_t header_crc; // CRC-32C of bytes [0, 60)
};
static_assert(sizeof(RecordHeader) == 64);

constexpr std::uint64_t padded(std::uint64_t n) {
    return (n + kAlignment - 1) / kAlignment * kAlignment;
}

/// What a writer needs to know of a record besides its type and payload.
struct RecordMeta {
    std::uint16_t sensor_id = kNoSensor;
    std::uint64_t frame_id = kNoFrame;
    std::int64_t stamp_ns = 0;
};

} // namespace slamfuse::stream
