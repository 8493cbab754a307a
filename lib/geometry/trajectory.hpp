#pragma once
// A trajectory: poses T_world_body with integer-nanosecond stamps (or frame indices only).
#include "geometry/se3.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace slamfuse::geometry {

struct Trajectory {
    std::vector<std::int64_t> stamps_ns; // empty when the poses have no time (KITTI without times)
    std::vector<Pose3> poses;
    std::vector<std::size_t> lines; // source line of each pose (1-based), for messages; may be empty
    std::string source;             // file name, or "stream"

    std::size_t size() const { return poses.size(); }
    bool empty() const { return poses.empty(); }
    bool has_stamps() const { return !stamps_ns.empty(); }
    /// Cumulative path length along the positions: d_0 = 0, d_i = d_{i-1} + |p_i - p_{i-1}|.
    std::vector<double> distances() const;
};

inline double to_seconds(std::int64_t ns) {
    return static_cast<double>(ns) * 1e-9;
}

} // namespace slamfuse::geometry
