#pragma once
// Which axes show a trajectory best: a top view spans the two axes along which it spreads most, a side
// view the most and the least spread (the vertical of a ground vehicle, whatever its frame convention).
#include <array>
#include <vector>

namespace slamfuse::plot {

/// Axes 0, 1, 2 (x, y, z) ordered by the extent (max - min) of `points` along them, largest first.
std::array<int, 3> axes_by_extent(const std::vector<std::array<double, 3>>& points);

} // namespace slamfuse::plot
