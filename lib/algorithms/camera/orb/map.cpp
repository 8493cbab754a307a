#include "algorithms/camera/orb/map.hpp"

#include <algorithm>

namespace slamfuse::algorithms::orb {

int Keyframe::tracked() const {
    return static_cast<int>(std::count_if(point.begin(), point.end(), [](int p) { return p >= 0; }));
}

std::vector<int> Map::local_points(int n, int last) const {
    std::vector<char> taken(points.size(), 0);
    std::vector<int> out;
    if (last < 0) last = static_cast<int>(keyframes.size()) - 1;
    const int first = std::max(0, last + 1 - n);
    for (int k = last; k >= first; --k)
        for (int p : keyframes[static_cast<std::size_t>(k)].point)
            if (p >= 0 && !taken[static_cast<std::size_t>(p)] && !points[static_cast<std::size_t>(p)].bad) {
                taken[static_cast<std::size_t>(p)] = 1;
                out.push_back(p);
            }
    return out;
}

} // namespace slamfuse::algorithms::orb
