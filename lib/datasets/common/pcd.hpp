#pragma once
// PCD point cloud files (PCL's format, version 0.7; DATA ascii or binary), as extracted from Newer College
// and DARPA SubT bags. Fields by name, as a PointCloud2's (lib/bag/points.hpp).
#include "stream/records.hpp"

#include <string>
#include <vector>

namespace slamfuse::datasets {

/// Reads `path`; per-point times relative to `stamp_ns`. Throws DatasetError naming the file for a
/// missing or malformed file and for DATA binary_compressed (not supported).
std::vector<stream::Point> read_pcd(const std::string& path, std::int64_t stamp_ns);

} // namespace slamfuse::datasets
