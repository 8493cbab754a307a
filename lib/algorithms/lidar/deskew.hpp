#pragma once
// Motion compensation of a scan with a constant velocity `twist_per_s` (the sensor's motion in its own
// frame, per second): a point measured at time t from the stamp is moved to the sensor frame at time
// `reference`, p' = exp((t - reference) xi) p.
#include "geometry/lie.hpp"
#include "algorithms/lidar/frame.hpp"

#include <vector>

namespace slamfuse::algorithms::lidar {

using geometry::Vector6d;

/// The scan's points deskewed; as measured when it has no times.
std::vector<Eigen::Vector3d> deskewed(const Scan& scan, const Vector6d& twist_per_s, double reference);
/// The same for the points at `indices` only.
std::vector<Eigen::Vector3d> deskewed(const Scan& scan, const std::vector<std::size_t>& indices,
                                      const Vector6d& twist_per_s, double reference);

/// The middle of the scan's point times, (min + max) / 2 (0 without times): deskewing to it halves the
/// largest extrapolation of the velocity, and so the distortion a velocity error leaves.
double mid_time(const Scan& scan);

} // namespace slamfuse::algorithms::lidar
