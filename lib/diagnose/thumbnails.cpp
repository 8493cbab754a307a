#include "diagnose/thumbnails.hpp"

#include "diagnose/thumbnail_image.hpp"
#include "modules/modules.hpp"

#include <algorithm>
#include <cmath>

namespace slamfuse::diagnose {

std::vector<unsigned char> encode_thumbnail(const stream::Image& image, int max_width) {
    return modules::get<ThumbnailModule>("thumbnails").encode(image, max_width);
}

std::vector<float> top_view_points(const stream::PointCloud& cloud, std::size_t max_points) {
    const std::size_t n = cloud.points.size();
    const std::size_t step =
        max_points == 0 ? n + 1 : std::max<std::size_t>(1, (n + max_points - 1) / max_points);
    std::vector<float> xy;
    for (std::size_t i = 0; i < n; i += step) {
        const stream::Point& p = cloud.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
        xy.push_back(p.x);
        xy.push_back(p.y);
    }
    return xy;
}

} // namespace slamfuse::diagnose
