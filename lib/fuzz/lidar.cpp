#include "fuzz/lidar.hpp"

#include "fuzz/rng.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamfuse::fuzz {

namespace {

double range_of(const stream::Point& p) {
    return std::sqrt(double{p.x} * p.x + double{p.y} * p.y + double{p.z} * p.z);
}

/// Moves p along its ray to range r.
void set_range(stream::Point& p, double r) {
    const double r0 = range_of(p);
    if (r0 <= 0) return;
    const double s = r / r0;
    p.x = static_cast<float>(p.x * s);
    p.y = static_cast<float>(p.y * s);
    p.z = static_cast<float>(p.z * s);
}

template <class Keep> void keep_if(std::vector<stream::Point>& points, Keep keep) {
    points.erase(std::remove_if(points.begin(), points.end(), [&](stream::Point& p) { return !keep(p); }),
                 points.end());
}

} // namespace

void perturb_lidar(const std::string& kind, const Values& v, std::vector<stream::Point>& points,
                   std::uint64_t seed) {
    Rng rng(seed);
    if (kind == "dropout") {
        const double p = get(v, "probability");
        keep_if(points, [&](stream::Point&) { return !rng.chance(p); });
    } else if (kind == "range_noise") {
        const double sd = get(v, "stddev_m");
        keep_if(points, [&](stream::Point& p) {
            const double r = range_of(p) + rng.normal(0, sd);
            if (r <= 0) return false;
            set_range(p, r);
            return true;
        });
    } else if (kind == "ring_dropout") {
        const double p = get(v, "probability");
        std::uint16_t rings = 0;
        for (const auto& pt : points)
            rings = std::max<std::uint16_t>(rings, pt.ring);
        std::vector<bool> lost(std::size_t{rings} + 1);
        for (std::size_t i = 0; i < lost.size(); ++i)
            lost[i] = rng.chance(p);
        keep_if(points, [&](stream::Point& pt) { return !lost[pt.ring]; });
    } else if (kind == "range_limit") {
        const double lo = get(v, "min_m"), hi = get(v, "max_m");
        keep_if(points, [&](stream::Point& p) {
            const double r = range_of(p);
            return r >= lo && r <= hi;
        });
    } else if (kind == "intensity_noise") {
        const double sd = get(v, "stddev");
        for (auto& p : points)
            p.intensity = static_cast<float>(std::max(0.0, p.intensity + rng.normal(0, sd)));
    } else if (kind == "fog") {
        // Koschmieder: extinction alpha = 3.912 / visibility; two-way transmission exp(-2 alpha r).
        const double alpha = 3.912 / get(v, "visibility_m"), false_p = get(v, "false_return");
        const double near_max = get(v, "near_max_m");
        keep_if(points, [&](stream::Point& p) {
            const double r = range_of(p), t = std::exp(-2.0 * alpha * r);
            if (rng.chance(t)) {
                p.intensity = static_cast<float>(p.intensity * t);
                return true;
            }
            const double reach = std::min(r, near_max);
            if (reach <= 0.5 || !rng.chance(false_p)) return false;
            set_range(p, rng.uniform(0.5, reach));
            p.intensity = 0;
            return true;
        });
    } else {
        throw std::invalid_argument("not a LiDAR perturbation: " + kind);
    }
}

} // namespace slamfuse::fuzz
