#pragma once
// PCD point cloud files (PCL's format), as extracted from Newer College and DARPA SubT bags, read through
// PCL's own reader in the module "pcd" (pcd_codec.hpp): DATA ascii, binary and binary_compressed, PCD
// versions 0.6 and 0.7. Fields by name, as a PointCloud2's (lib/bag/points.hpp); VIEWPOINT is not applied.
#include "stream/records.hpp"

#include <span>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// Reads `path`; per-point times relative to `stamp_ns`. Throws DatasetError naming the file for a
/// missing or malformed file (and when the module cannot be loaded).
std::vector<stream::Point> read_pcd(const std::string& path, std::int64_t stamp_ns);

/// Writes `points` to `path` as a DATA binary PCD file (pcd_codec.hpp: x y z intensity time ring) through
/// a stream::OutputFile. Throws DatasetError.
void write_pcd(const std::string& path, std::span<const stream::Point> points);

} // namespace slamfuse::datasets
