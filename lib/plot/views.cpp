#include "plot/views.hpp"

#include <algorithm>

namespace slamfuse::plot {

std::array<int, 3> axes_by_extent(const std::vector<std::array<double, 3>>& points) {
    std::array<double, 3> extent{};
    for (int k = 0; k < 3 && !points.empty(); ++k) {
        const auto [lo, hi] = std::minmax_element(points.begin(), points.end(),
                                                  [k](const auto& p, const auto& q) { return p[k] < q[k]; });
        extent[k] = (*hi)[k] - (*lo)[k];
    }
    std::array<int, 3> order{0, 1, 2};
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return extent[x] > extent[y]; });
    return order;
}

} // namespace slamfuse::plot
