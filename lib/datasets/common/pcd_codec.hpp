#pragma once
// The boundary to PCL's PCD files: the module slamfuse-pcd.so (pcd_codec.cpp) reads them through
// pcl::PCDReader (DATA ascii, binary and binary_compressed) and makes the bytes of binary ones with
// pcl::PCDWriter's header; pcd.cpp loads it on the first PCD file (PCL's io library brings VTK and OpenNI,
// about 65 libraries, which a tool that reads no PCD never loads).
#include "bag/points.hpp"
#include "stream/records.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// A PCD file's points as stored: `height` rows of `width` points, each `point_step` bytes with the fields
/// at their offsets (a field of COUNT n is its first element; PCL's type codes: bag::PointFieldDesc).
struct PcdCloud {
    std::uint32_t width = 0, height = 0, point_step = 0;
    std::vector<bag::PointFieldDesc> fields;
    std::vector<std::uint8_t> data; // width * height * point_step bytes, rows one after another
    std::string failure;            // why the last read into this failed (what `read` returns)
};

/// The table of module "pcd". Each returns nullptr, or what went wrong (no file name).
struct PcdModule {
    const char* (*read)(const std::string& path, PcdCloud& out);
    /// The bytes of a PCD file of `points` (DATA binary, one row): fields x y z intensity time (F 4;
    /// time in seconds after the scan's stamp) and ring (U 2), each point 24 bytes as in the stream.
    const char* (*encode_binary)(std::span<const stream::Point> points, std::string& bytes);
};

} // namespace slamfuse::datasets
