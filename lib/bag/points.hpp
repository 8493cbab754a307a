#pragma once
// Points of any field layout (PointCloud2, PCD) to LiDAR returns: fields found by name, any numeric type.
// C++17, no ROS: shared by the bag decoder and lib/datasets' PCD reader.
#include "bag/bag.hpp"

#include <string>
#include <vector>

namespace slamfuse::bag {

/// A field of a point: its name, byte offset in the point, and its type as sensor_msgs/PointField codes
/// (1 int8, 2 uint8, 3 int16, 4 uint16, 5 int32, 6 uint32, 7 float32, 8 float64), and PCL's 9 int64, 10
/// uint64.
struct PointFieldDesc {
    std::string name;
    std::uint32_t offset = 0;
    std::uint8_t datatype = 0;
};
std::uint32_t size_of_datatype(std::uint8_t datatype); // throws std::invalid_argument for an unknown code

/// Decodes `rows` x `cols` little-endian points (row r, column c at r * row_step + c * point_step):
/// x, y, z, intensity (else reflectivity, else 0), ring (else 0), time relative to `stamp_ns` from `time`
/// (float: s), `t` (float: s; integer: ns) or `timestamp` (absolute; float: s, integer: ns). Points with
/// non-finite or all-zero x, y, z are left out. Throws std::invalid_argument when x, y, z are missing, a
/// field lies outside the point, or `size` is too short.
std::vector<CloudPoint> decode_points(const std::uint8_t* data, std::size_t size, std::uint32_t rows,
                                      std::uint32_t cols, std::size_t row_step, std::uint32_t point_step,
                                      const std::vector<PointFieldDesc>& fields, std::int64_t stamp_ns);

} // namespace slamfuse::bag
