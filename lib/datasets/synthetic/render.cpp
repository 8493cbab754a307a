#include "datasets/synthetic/render.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

namespace slamfuse::datasets::synthetic {

namespace {
/// Runs fn(begin, end) over [0, n) in contiguous chunks on the machine's cores (results must not depend
/// on the split: callers write to disjoint slots).
void parallel_for(std::size_t n, const std::function<void(std::size_t, std::size_t)>& fn) {
    const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 8);
    if (threads == 1 || n < 64) return fn(0, n);
    std::vector<std::thread> pool;
    const std::size_t chunk = (n + threads - 1) / threads;
    for (std::size_t b = 0; b < n; b += chunk)
        pool.emplace_back(fn, b, std::min(n, b + chunk));
    for (auto& t : pool)
        t.join();
}
} // namespace

std::vector<stream::Point> render_lidar(const Scene& scene, const LidarConfig& c,
                                        const std::function<Eigen::Isometry3d(double)>& sensor_pose,
                                        double t0, Random& noise) {
    std::vector<double> sin_el(c.beams), cos_el(c.beams);
    for (std::uint32_t b = 0; b < c.beams; ++b) {
        const double el =
            (c.fov_down_deg + (c.beams > 1 ? b * (c.fov_up_deg - c.fov_down_deg) / (c.beams - 1) : 0)) *
            std::numbers::pi / 180;
        sin_el[b] = std::sin(el), cos_el[b] = std::cos(el);
    }
    // Ranges of every (column, beam) first, in parallel; noise afterwards in one fixed order, so that the
    // output does not depend on the number of threads.
    std::vector<float> range(static_cast<std::size_t>(c.columns) * c.beams, -1.0f), shade(range.size());
    parallel_for(c.columns, [&](std::size_t begin, std::size_t end) {
        Hit hit;
        for (std::size_t col = begin; col < end; ++col) {
            const Eigen::Isometry3d T = sensor_pose(t0 + c.period * col / c.columns);
            const double az = 2 * std::numbers::pi * col / c.columns;
            const double ca = std::cos(az), sa = std::sin(az);
            for (std::uint32_t b = 0; b < c.beams; ++b) {
                const Eigen::Vector3d d_w =
                    T.linear() * Eigen::Vector3d(cos_el[b] * ca, cos_el[b] * sa, sin_el[b]);
                if (!cast(scene, T.translation(), d_w, c.max_range, hit) || hit.t < c.min_range) continue;
                range[col * c.beams + b] = static_cast<float>(hit.t);
                shade[col * c.beams + b] = hit.intensity;
            }
        }
    });
    std::vector<stream::Point> points;
    points.reserve(range.size());
    for (std::uint32_t col = 0; col < c.columns; ++col) {
        const double az = 2 * std::numbers::pi * col / c.columns;
        const double ca = std::cos(az), sa = std::sin(az);
        const float dt = static_cast<float>(c.period * col / c.columns);
        for (std::uint32_t b = 0; b < c.beams; ++b) {
            const std::size_t k = static_cast<std::size_t>(col) * c.beams + b;
            if (range[k] < 0) continue;
            const double r = range[k] + c.range_noise * noise.normal();
            points.push_back({static_cast<float>(r * cos_el[b] * ca), static_cast<float>(r * cos_el[b] * sa),
                              static_cast<float>(r * sin_el[b]), shade[k], dt, static_cast<std::uint16_t>(b),
                              0});
        }
    }
    return points;
}

void render_camera(const Scene& scene, const CameraConfig& c, const Eigen::Isometry3d& T,
                   std::vector<std::uint8_t>* rgb, std::vector<std::uint8_t>* gray,
                   std::vector<std::uint16_t>* depth) {
    const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
    if (rgb) rgb->assign(3 * n, 0);
    if (gray) gray->assign(n, 0);
    if (depth) depth->assign(n, 0);
    const Eigen::Matrix3d R = T.linear();
    const Eigen::Vector3d o = T.translation();
    const int grid = std::max(1, c.supersampling);
    // The ray through image point (x, y) cast into the scene up to max_range along the optical axis: the
    // ray's length per unit of depth (to turn hit.t into z), or 0 for no hit.
    const auto cast_pixel = [&](double x, double y, Hit& hit) {
        const Eigen::Vector3d ray((x - c.cx) / c.fx, (y - c.cy) / c.fy, 1.0);
        const double norm = ray.norm();
        return cast(scene, o, R * (ray / norm), c.max_range * norm, hit) ? norm : 0.0;
    };
    parallel_for(c.height, [&](std::size_t v_begin, std::size_t v_end) {
        Hit hit;
        for (std::size_t v = v_begin; v < v_end; ++v) {
            for (std::uint32_t u = 0; u < c.width; ++u) {
                const std::size_t k = static_cast<std::size_t>(v) * c.width + u;
                // Depth from the ray through the pixel centre; intensity and colour the mean over a
                // grid x grid set of rays spread evenly over the pixel (a box filter: no aliasing of the
                // texture cells that get smaller than a pixel far away).
                if (depth) {
                    if (const double norm = cast_pixel(double(u), double(v), hit)) {
                        const double z = hit.t / norm; // distance along the optical axis
                        const double raw = std::round(z * c.depth_scale);
                        (*depth)[k] = raw >= 65535 ? 0 : static_cast<std::uint16_t>(raw);
                    }
                }
                if (!rgb && !gray) continue;
                float shade = 0;
                Eigen::Vector3f colour(0, 0, 0);
                for (int i = 0; i < grid; ++i)
                    for (int j = 0; j < grid; ++j) {
                        const double x = u + (j + 0.5) / grid - 0.5, y = v + (i + 0.5) / grid - 0.5;
                        float s = 0.75f - 0.25f * static_cast<float>(y) / c.height; // sky
                        Eigen::Vector3f col(0.55f, 0.7f, 0.9f);
                        if (cast_pixel(x, y, hit)) {
                            s = camera_texture(hit.point, hit.material);
                            col = material_color(hit.material);
                        }
                        shade += s;
                        colour += (s * col).cwiseMin(1.0f);
                    }
                const float w = 1.0f / static_cast<float>(grid * grid);
                if (rgb)
                    for (int ch = 0; ch < 3; ++ch)
                        (*rgb)[3 * k + ch] = static_cast<std::uint8_t>(std::lround(255.0f * w * colour[ch]));
                if (gray) (*gray)[k] = static_cast<std::uint8_t>(std::lround(255.0f * w * shade));
            }
        }
    });
}

} // namespace slamfuse::datasets::synthetic
