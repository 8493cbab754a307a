#pragma once
// A small ROS 1 bag with known contents, written with Debian's rosbag::Bag writer (C++17, no slamfuse code).
// Every value is a formula of the message index, stated here, so tests can expect them independently.
#include <cstdint>
#include <string>

namespace slamfuse::test {

inline constexpr std::int64_t kBagT0 = 1'000'000'000'000; // 1000 s, in ns
inline constexpr int kScans = 5;                          // 10 Hz
inline constexpr int kImuRate = 100, kImuSamples = 60;    // from t0 - 0.05 s
inline constexpr int kPoses = 12;                         // 20 Hz from t0 - 0.05 s

/// Topics and contents (k = message index, i = point or pixel index):
/// - /os_cloud_node/points, PointCloud2 in the Ouster layout (x y z float32 at 0 4 8, intensity float32
///   at 16, t uint32 ns at 20, reflectivity uint16 at 24, ring uint16 at 26, point_step 32), stamp
///   t0 + k * 0.1 s, 1 x 6 points: points 0..3 are x = k + 0.25 i, y = -i, z = 0.5, intensity 10 i,
///   t = i ms, ring = i; point 4 is NaN, point 5 is (0, 0, 0) (no return).
/// - /velodyne_points, PointCloud2 in the Velodyne layout (x y z intensity float32, ring uint16 at 16,
///   time float32 s at 18, point_step 22), 2 scans at t0 + k * 0.1 s, 2 x 2 points (height 2):
///   point i: x = 1 + i, y = 2 * k, z = -1, intensity i + 0.5, ring 15 - i, time -0.01 i.
/// - /camera/image_raw, Image mono8 4 x 3, step 6 (padded), stamp t0 + k * 0.1 s + 10 ms, pixel (r, c) =
///   10 k + 4 r + c.
/// - /camera/rgb rgb8 2 x 1: pixel c = (c, 100 + c, 200 + k); /camera/depth 16UC1 2 x 1: 1000 + c + k;
///   /camera/depth32 32FC1 2 x 1: 0.5 + c; /camera/compressed: a PNG of the mono8 image; one message
///   each per scan stamp (same stamps as the images).
/// - /imu/data, Imu, stamp t0 - 0.05 s + j * 10 ms: gyro (0.01 j, -0.02, 0.03), accel (0.1, 0.2, 9.81 + 0.001
/// j).
/// - /ground_truth, PoseStamped, stamp t0 - 0.05 s + j * 50 ms: position (0.1 j, 2, -0.5 j),
///   orientation rotation about z by 0.1 j rad (q = (0, 0, sin(0.05 j), cos(0.05 j))).
/// - /odom Odometry (child base_link), /pose_cov PoseWithCovarianceStamped, /transform TransformStamped
///   (child sensor): the same poses as /ground_truth.
/// - /tf TFMessage, one message per pose j with two transforms: odom -> base_link (the /ground_truth
///   pose) and base_link -> camera (translation (0, 0, 1), identity).
/// - /path nav_msgs/Path: two messages; the last holds the first 3 /ground_truth poses.
/// `lz4` compresses the chunks.
void write_sample_bag(const std::string& path, bool lz4 = true);

inline constexpr int kCalibratedScans = 3;
/// A bag with calibration: /tf_static (one TFMessage) holds base_link -> os_sensor (t (0.1, 0, 0.3),
/// rotation about z by 90 degrees), base_link -> camera_link (t (0.2, 0.05, 0.1), identity),
/// camera_link -> camera_optical (ROS's optical-frame rotation, q (-0.5, 0.5, -0.5, 0.5): optical x, y, z
/// along link -y, -z, x), base_link -> imu_link (t (0, 0, 0.05), rotation about x by 180 degrees), and
/// map -> odom (unrelated). kCalibratedScans times at t0 + k * 0.1 s: /os_cloud_node/points (frame
/// os_sensor, one point (1 + k, 0, 0)), /imu/data (frame "/imu_link", ROS 1's leading slash); 10 ms later
/// /camera/image_raw (mono8 4 x 3, frame camera_optical) with /camera/camera_info (4 x 3, plumb_bob, D (-0.1,
/// 0.01, 0.001, -0.002, 0.0005), K fx 100, fy 101, cx 2, cy 1.5, P fx = fy = 98, cx 2.5, cy 1.25) and
/// /camera/wrong_info (the same for 8 x 6 images); /camera/image_rect holds the same images as
/// /camera/image_raw. Ground truth (Odometry in map, at the scans' times): /ground_truth/os_sensor (child
/// "/os_sensor", at (k, 2, 0), unrotated) and /ground_truth/elsewhere (the same poses, child "elsewhere",
/// a frame /tf_static does not have).
void write_calibrated_bag(const std::string& path);

/// Topics named as in the DARPA SubT reference bags, under a robot's namespace: kCalibratedScans times at
/// t0 + k * 0.1 s /sherman/lidar_points (one point (2 + k, 0, 0)), /sherman/imu/data, /sherman/odom
/// (Odometry, identity), and 10 ms later /sherman/multisense/left/image_rect_color (mono8 4 x 3).
void write_subt_bag(const std::string& path);

} // namespace slamfuse::test
