#include "fuzz/depth.hpp"

#include "fuzz/rng.hpp"

#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace slamfuse::fuzz {

namespace {

/// body(z, rng) for every valid pixel, rows in parallel, each row with its own generator.
template <class F> void each_valid(cv::Mat& m, std::uint64_t seed, F body) {
    cv::parallel_for_(cv::Range(0, m.rows), [&](const cv::Range& range) {
        for (int y = range.start; y < range.end; ++y) {
            Rng rng(derive_seed(seed, {static_cast<std::uint64_t>(y)}));
            float* row = m.ptr<float>(y);
            for (int x = 0; x < m.cols; ++x)
                if (row[x] > 0) body(row[x], rng);
        }
    });
}

/// Pixels whose depth differs from a valid right or lower neighbour by more than `jump`, grown by `width`.
cv::Mat edge_mask(const cv::Mat& m, double jump, int width) {
    cv::Mat edges = cv::Mat::zeros(m.size(), CV_8U);
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) {
            const float z = m.at<float>(y, x);
            if (z <= 0) continue;
            if (x + 1 < m.cols && m.at<float>(y, x + 1) > 0 && std::abs(m.at<float>(y, x + 1) - z) > jump)
                edges.at<std::uint8_t>(y, x) = edges.at<std::uint8_t>(y, x + 1) = 255;
            if (y + 1 < m.rows && m.at<float>(y + 1, x) > 0 && std::abs(m.at<float>(y + 1, x) - z) > jump)
                edges.at<std::uint8_t>(y, x) = edges.at<std::uint8_t>(y + 1, x) = 255;
        }
    if (width > 1)
        cv::dilate(edges, edges,
                   cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * width - 1, 2 * width - 1)));
    return edges;
}

} // namespace

void perturb_depth(const std::string& kind, const Values& v, cv::Mat& m, std::uint64_t seed) {
    if (m.type() != CV_32F) throw std::invalid_argument("depth perturbations work on metres (CV_32F)");
    if (kind == "depth_noise") {
        const double s0 = get(v, "sigma0"), s2 = get(v, "sigma2");
        each_valid(m, seed, [&](float& z, Rng& rng) {
            const double noisy = z + rng.normal(0, s0 + s2 * z * z);
            z = noisy > 0 ? static_cast<float>(noisy) : 0.0f;
        });
    } else if (kind == "depth_holes") {
        const double p = get(v, "fraction");
        each_valid(m, seed, [&](float& z, Rng& rng) {
            if (rng.chance(p)) z = 0;
        });
    } else if (kind == "depth_edge_holes") {
        m.setTo(0.0f, edge_mask(m, get(v, "jump_m"), static_cast<int>(get(v, "width"))));
    } else if (kind == "depth_quantise") {
        const double step = get(v, "step_m");
        each_valid(m, seed, [&](float& z, Rng&) { z = static_cast<float>(step * std::round(z / step)); });
    } else if (kind == "depth_range") {
        // Compared as floats, the precision the depth is held in.
        const float lo = static_cast<float>(get(v, "min_m")), hi = static_cast<float>(get(v, "max_m"));
        each_valid(m, seed, [&](float& z, Rng&) {
            if (z < lo || z > hi) z = 0;
        });
    } else {
        throw std::invalid_argument("not a depth perturbation: " + kind);
    }
}

} // namespace slamfuse::fuzz
