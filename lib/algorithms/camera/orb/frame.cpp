#include "algorithms/camera/orb/frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamfuse::algorithms::orb {

Extractor::Extractor(const OrbConfig& config)
    : config_(config),
      orb_(cv::ORB::create(3 * config.features, static_cast<float>(config.scale_factor), config.levels, 19, 0,
                           2, cv::ORB::HARRIS_SCORE, 31, config.fast_threshold)) {
    for (int l = 0; l < config.levels; ++l)
        sigma_.push_back(std::pow(config.scale_factor, l));
}

Frame Extractor::extract(const cv::Mat& gray) const {
    Frame frame;
    std::vector<cv::KeyPoint> all;
    orb_->detect(gray, all);
    // Keep the strongest of each 48-pixel cell, about features / cells each.
    constexpr int kCell = 48;
    const int cols = (gray.cols + kCell - 1) / kCell, rows = (gray.rows + kCell - 1) / kCell;
    const std::size_t per_cell = std::max<std::size_t>(2, 2 * config_.features / (cols * rows));
    std::vector<std::vector<cv::KeyPoint>> cells(static_cast<std::size_t>(cols * rows));
    for (const cv::KeyPoint& k : all)
        cells[static_cast<std::size_t>(static_cast<int>(k.pt.y) / kCell * cols +
                                       static_cast<int>(k.pt.x) / kCell)]
            .push_back(k);
    std::vector<cv::KeyPoint> kept;
    for (auto& cell : cells) {
        std::sort(cell.begin(), cell.end(),
                  [](const auto& a, const auto& b) { return a.response > b.response; });
        if (cell.size() > per_cell) cell.resize(per_cell);
        kept.insert(kept.end(), cell.begin(), cell.end());
    }
    if (kept.size() > static_cast<std::size_t>(config_.features)) {
        std::sort(kept.begin(), kept.end(),
                  [](const auto& a, const auto& b) { return a.response > b.response; });
        kept.resize(static_cast<std::size_t>(config_.features));
    }
    if (!kept.empty()) orb_->compute(gray, kept, frame.descriptors);
    frame.keypoints = std::move(kept);
    frame.depth.assign(frame.size(), 0.0);
    frame.u_right.assign(frame.size(), -1.0);
    return frame;
}

void depth_from_image(Frame& frame, const cv::Mat& depth, double scale, double max_depth, double bf) {
    for (std::size_t i = 0; i < frame.size(); ++i) {
        const int u = static_cast<int>(std::lround(frame.keypoints[i].pt.x));
        const int v = static_cast<int>(std::lround(frame.keypoints[i].pt.y));
        if (u < 0 || v < 0 || u >= depth.cols || v >= depth.rows) continue;
        const double z =
            depth.type() == CV_32FC1 ? depth.at<float>(v, u) : depth.at<std::uint16_t>(v, u) / scale;
        if (!(z > 0.05) || !(z <= max_depth)) continue;
        frame.depth[i] = z;
        frame.u_right[i] = frame.keypoints[i].pt.x - bf / z;
    }
}

namespace {

/// Sum of absolute differences of 11x11 patches centred at (ul, v) and (ur, v); max when off the image.
double sad(const cv::Mat& a, const cv::Mat& b, int ul, int ur, int v) {
    constexpr int w = 5;
    if (v - w < 0 || v + w >= a.rows || ul - w < 0 || ul + w >= a.cols || ur - w < 0 || ur + w >= b.cols)
        return std::numeric_limits<double>::max();
    int s = 0;
    for (int dy = -w; dy <= w; ++dy) {
        const std::uint8_t* pa = a.ptr<std::uint8_t>(v + dy);
        const std::uint8_t* pb = b.ptr<std::uint8_t>(v + dy);
        for (int dx = -w; dx <= w; ++dx)
            s += std::abs(int{pa[ul + dx]} - int{pb[ur + dx]});
    }
    return s;
}

} // namespace

void depth_from_stereo(Frame& left, const Frame& right, const cv::Mat& left_image, const cv::Mat& right_image,
                       const StereoRig& rig, const OrbConfig& config, const std::vector<double>& sigma) {
    const int rows = left_image.rows;
    std::vector<std::vector<int>> by_row(static_cast<std::size_t>(rows));
    for (std::size_t j = 0; j < right.size(); ++j) {
        const double r = 2 * sigma[static_cast<std::size_t>(right.keypoints[j].octave)];
        const int lo = std::max(0, static_cast<int>(std::floor(right.keypoints[j].pt.y - r)));
        const int hi = std::min(rows - 1, static_cast<int>(std::ceil(right.keypoints[j].pt.y + r)));
        for (int y = lo; y <= hi; ++y)
            by_row[static_cast<std::size_t>(y)].push_back(static_cast<int>(j));
    }
    const double bf = rig.camera.fx * rig.baseline;
    const double max_z = config.stereo_max_depth * rig.baseline;
    const double min_disparity = bf / max_z;
    const double max_disparity = bf / 0.2; // nothing nearer than 20 cm
    for (std::size_t i = 0; i < left.size(); ++i) {
        const cv::KeyPoint& kl = left.keypoints[i];
        const int y = std::clamp(static_cast<int>(std::lround(kl.pt.y)), 0, rows - 1);
        int best = config.match_distance, best_j = -1;
        for (int j : by_row[static_cast<std::size_t>(y)]) {
            const cv::KeyPoint& kr = right.keypoints[static_cast<std::size_t>(j)];
            if (std::abs(kr.octave - kl.octave) > 1) continue;
            const double d = kl.pt.x - kr.pt.x;
            if (d < min_disparity || d > max_disparity) continue;
            const int dist = static_cast<int>(cv::norm(left.descriptors.row(static_cast<int>(i)),
                                                       right.descriptors.row(j), cv::NORM_HAMMING));
            if (dist < best) best = dist, best_j = j;
        }
        if (best_j < 0) continue;
        // Subpixel: SAD over integer shifts of the right patch, then a parabola through the best three.
        const int ul = static_cast<int>(std::lround(kl.pt.x));
        const int ur0 = static_cast<int>(std::lround(right.keypoints[static_cast<std::size_t>(best_j)].pt.x));
        std::array<double, 11> cost;
        for (int s = -5; s <= 5; ++s)
            cost[static_cast<std::size_t>(s + 5)] = sad(left_image, right_image, ul, ur0 + s, y);
        const auto m = std::min_element(cost.begin(), cost.end());
        const int k = static_cast<int>(m - cost.begin());
        if (*m == std::numeric_limits<double>::max() || k == 0 || k == 10) continue;
        const double c0 = cost[static_cast<std::size_t>(k - 1)], c1 = *m,
                     c2 = cost[static_cast<std::size_t>(k + 1)];
        const double denom = c0 - 2 * c1 + c2;
        const double delta = denom > 0 ? 0.5 * (c0 - c2) / denom : 0;
        if (std::abs(delta) > 1) continue;
        const double disparity = ul - (ur0 + (k - 5) + delta);
        if (disparity < min_disparity || disparity > max_disparity) continue;
        left.depth[i] = bf / disparity;
        left.u_right[i] = kl.pt.x - disparity;
    }
}

} // namespace slamfuse::algorithms::orb
