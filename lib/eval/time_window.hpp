#pragma once
// Restricting the ground truth to a time window before association (evo's --t_start / --t_end).
#include "geometry/trajectory.hpp"

#include <cstdint>
#include <optional>

namespace slamfuse::eval {

/// Absolute stamps, inclusive, as evo's PoseTrajectory3D.reduce_to_time_range (which evo_ape and evo_rpe
/// apply to the reference only): estimates outside the window find no partner, or only the ground truth
/// just inside it within --max-dt.
struct TimeWindow {
    std::optional<std::int64_t> start_ns, end_ns;
    bool active() const { return start_ns || end_ns; }
};

/// The poses with start <= t <= end. Throws std::invalid_argument when start > end, std::runtime_error
/// when the trajectory has no stamps or no pose is left.
geometry::Trajectory within(const geometry::Trajectory& trajectory, const TimeWindow& window);

} // namespace slamfuse::eval
