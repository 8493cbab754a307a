#pragma once
// ROS 1 bags (format 2.0, any chunk compression) through Debian's librosbag_storage. ROS and boost stay
// inside the module slamfuse-rosbag.so (bag.cpp, loaded when the first bag is opened: reader.hpp): this
// header is plain structs. The ROS message headers need C++17 (they use
// std::allocator<void>::rebind, gone in C++20), so this header and the files that decode messages keep to
// C++17 and know nothing of lib/stream; bag/stream.hpp turns these structs into stream records.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamfuse::bag {

/// A bag that cannot be opened or read, a topic it lacks, a message type we do not decode. The message
/// starts with the file name and is one line.
class BagError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct TopicInfo {
    std::string name;
    std::string type; // "sensor_msgs/PointCloud2"
    std::uint64_t messages = 0;
};

/// A pose from a pose topic: PoseStamped, PoseWithCovarianceStamped, TransformStamped, Odometry, Path
/// (each pose of the last message), TFMessage (each transform). `frame` is the header's frame_id,
/// `child` the child frame (TransformStamped, TFMessage, Odometry), else empty.
struct PoseSample {
    std::int64_t stamp_ns = 0;
    std::array<double, 3> t{0, 0, 0};
    std::array<double, 4> q{0, 0, 0, 1}; // x, y, z, w
    std::string frame, child;
};

/// Pixel layouts an image is decoded to (16-bit and float values little endian).
enum class Encoding { Mono8, Rgb8, Bgr8, Mono16, Depth16, Depth32F };
std::uint32_t bytes_per_pixel(Encoding encoding);

/// A decoded image: rows of width * bytes_per_pixel(encoding) bytes, no padding.
struct ImageMessage {
    std::int64_t stamp_ns = 0;
    std::uint32_t width = 0, height = 0;
    Encoding encoding = Encoding::Mono8;
    std::vector<std::uint8_t> pixels;
};

/// A CompressedImage message as it is: its format field ("png", "jpeg", ...) and the file's bytes.
struct CompressedImageMessage {
    std::int64_t stamp_ns = 0;
    std::string format;
    std::vector<std::byte> data;
};

/// One return in the sensor frame; time in seconds relative to the cloud's stamp.
struct CloudPoint {
    float x = 0, y = 0, z = 0, intensity = 0, time = 0;
    std::uint16_t ring = 0;
};
struct CloudMessage {
    std::int64_t stamp_ns = 0;
    std::vector<CloudPoint> points;
};

/// An IMU sample: rad/s and m/s^2 in the IMU frame.
struct ImuMessage {
    std::int64_t stamp_ns = 0;
    std::array<double, 3> gyro{}, accel{};
};

/// A sensor_msgs/CameraInfo: the calibrated image size, the distortion model's name ("plumb_bob",
/// "rational_polynomial", "equidistant", ...) and coefficients D, the intrinsic matrix K (3x3, row-major)
/// of the raw images, the projection matrix P (3x4, row-major) of the rectified ones, and the header's
/// frame_id.
struct CameraInfoMessage {
    std::int64_t stamp_ns = 0;
    std::uint32_t width = 0, height = 0;
    std::string distortion_model;
    std::vector<double> D;
    std::array<double, 9> K{};
    std::array<double, 12> P{};
    std::string frame;
};

/// Message types of each kind.
bool is_pose_type(const std::string& type);
bool is_cloud_type(const std::string& type);
bool is_image_type(const std::string& type); // Image and CompressedImage
bool is_imu_type(const std::string& type);
bool is_camera_info_type(const std::string& type);

class Reader;

class Bag {
  public:
    /// Opens and indexes the bag; throws BagError ("PATH: not a readable ROS 1 bag (...)").
    /// Loads the ROS module on first use (BagError naming the path when it cannot be loaded).
    explicit Bag(const std::string& path);
    ~Bag();
    Bag(Bag&&) noexcept;
    Bag& operator=(Bag&&) noexcept;

    const std::string& path() const;
    /// Every topic, by name.
    std::vector<TopicInfo> topics() const;
    /// The topic's info; BagError "PATH: no topic T (topics: a, b)" when absent.
    TopicInfo topic(const std::string& name) const;

    /// Header stamps of the topic's messages in bag order (a TFMessage has no header: the bag's
    /// receive time). Index i below is a position in this list.
    std::vector<std::int64_t> stamps(const std::string& topic) const;

    /// Every pose of a pose topic, in bag order.
    std::vector<PoseSample> poses(const std::string& topic) const;
    /// Message i of a PointCloud2 topic: x, y, z (float32/float64), intensity (any numeric type, 0 when
    /// absent), ring (0 when absent), per-point time relative to the header stamp from a `time` field
    /// (Velodyne: float s), `t` (Ouster: uint32 ns) or `timestamp` (float64 absolute s). Points whose
    /// x, y, z are not finite, or all zero (no return), are left out.
    CloudMessage cloud(const std::string& topic, std::size_t i) const;
    /// Message i of an Image (mono8, rgb8, bgr8, mono16, 16UC1 -> Depth16, 32FC1 -> Depth32F) or a
    /// CompressedImage (JPEG/PNG, decoded to Mono8, Bgr8 or Mono16) topic.
    ImageMessage image(const std::string& topic, std::size_t i) const;
    /// Message i of a CompressedImage topic, not decoded; nothing for an Image topic.
    std::optional<CompressedImageMessage> compressed_image(const std::string& topic, std::size_t i) const;
    /// Message i of an Imu topic (angular velocity, linear acceleration).
    ImuMessage imu(const std::string& topic, std::size_t i) const;
    /// Message i of a CameraInfo topic.
    CameraInfoMessage camera_info(const std::string& topic, std::size_t i) const;
    /// The header frame_id of message i of a topic whose messages start with a std_msgs/Header (every
    /// data type above; BagError for a TFMessage topic or a message too short to hold a header).
    std::string frame_id(const std::string& topic, std::size_t i) const;

  private:
    std::string path_;
    std::unique_ptr<Reader> reader_;
};

} // namespace slamfuse::bag
