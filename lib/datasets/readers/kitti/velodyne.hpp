#pragma once
// KITTI Velodyne scans: float32 x, y, z, reflectance per point (.bin), with ring and per-point time derived.
#include "stream/records.hpp"

#include <string>
#include <vector>

namespace slamfuse::datasets {

/// Reads a .bin scan. Rings: KITTI stores the HDL-64E's lasers one after another, each sweeping the
/// azimuth counter-clockwise from just left of forward round to just right of it, so a new ring starts where
/// the azimuth atan2(y, x) steps from negative to non-negative (ring 0 is the first laser in the file, the
/// uppermost). Time: the sensor spins clockwise and the record's stamp is the moment it faces forward
/// (KITTI timestamps.txt), so a point at azimuth a was measured at  -a / (2 pi) * period  seconds from the
/// stamp (period = the scan's end minus start time; 0.1 s when unknown). Throws DatasetError naming the
/// file if its size is not a multiple of 16 bytes.
std::vector<stream::Point> read_velodyne_bin(const std::string& path, double period_s,
                                             std::uint16_t beams = 64);

} // namespace slamfuse::datasets
