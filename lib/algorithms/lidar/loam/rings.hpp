#pragma once
// loam's scan lines: which laser (ring) measured each point, and each ring's points in azimuth order.
// The ring comes from the stream's ring field when it carries one (any point with ring > 0: slam-convert
// kitti numbers the HDL-64E's lasers from the azimuth wrap of the scan order, the synthetic generator by
// beam). Without it, from the elevation angle e = atan2(z, |xy|):
//  - with the sensor's beam count and vertical fov (SensorInfo beams, fov_up_deg, fov_down_deg), the
//    nearest of `beams` evenly spaced angles, ring = round((e - down) / (up - down) (beams - 1)), exact for
//    evenly spaced sensors (VLP-16, HDL-32E, the generator), approximate for the HDL-64E (two blocks of
//    about 1/3 and 1/2 degree spacing: neighbouring lasers can share a ring);
//  - otherwise by clustering: elevations sorted, a new ring wherever two consecutive ones differ by more
//    than `gap_deg`.
#include "algorithms/lidar/frame.hpp"

#include <cstdint>
#include <vector>

namespace slamfuse::algorithms::loam {

struct RingSpec {
    std::uint32_t beams = 0; // 0: unknown
    double fov_up_deg = 0, fov_down_deg = 0;
    double gap_deg = 0.15; // clustering without a description
    bool use_field = true; // false: from the elevation even when the stream has a ring field
};

/// One ring number per point (see above).
std::vector<std::uint16_t> assign_rings(const lidar::Scan& scan, const RingSpec& spec);

/// The point indices of each ring, ordered by azimuth atan2(y, x); empty rings are left out.
std::vector<std::vector<std::size_t>> ring_lines(const std::vector<Eigen::Vector3d>& points,
                                                 const std::vector<std::uint16_t>& rings);

} // namespace slamfuse::algorithms::loam
