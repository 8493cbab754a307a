#include "algorithms/camera/orb/matching.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/core/hal/hal.hpp>

namespace slamfuse::algorithms::orb {

namespace {

/// Keeps, for each keypoint, the match of least distance.
std::vector<Match> unique_keypoints(const std::vector<Match>& matches, const std::vector<int>& distance,
                                    std::size_t keypoints) {
    std::vector<int> best(keypoints, -1);
    for (std::size_t m = 0; m < matches.size(); ++m) {
        int& b = best[static_cast<std::size_t>(matches[m].keypoint)];
        if (b < 0 || distance[m] < distance[static_cast<std::size_t>(b)]) b = static_cast<int>(m);
    }
    std::vector<Match> out;
    for (int b : best)
        if (b >= 0) out.push_back(matches[static_cast<std::size_t>(b)]);
    return out;
}

} // namespace

std::vector<Match> match_by_projection(const Map& map, const std::vector<int>& points, const Frame& frame,
                                       const Pinhole& camera, const Eigen::Isometry3d& T_cw, double radius,
                                       int max_distance, const std::vector<double>& sigma) {
    constexpr int kCell = 16;
    const int cols = (camera.width + kCell - 1) / kCell, rows = (camera.height + kCell - 1) / kCell;
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(cols * rows));
    for (std::size_t i = 0; i < frame.size(); ++i) {
        const int cx = std::clamp(static_cast<int>(frame.keypoints[i].pt.x) / kCell, 0, cols - 1);
        const int cy = std::clamp(static_cast<int>(frame.keypoints[i].pt.y) / kCell, 0, rows - 1);
        grid[static_cast<std::size_t>(cy * cols + cx)].push_back(static_cast<int>(i));
    }
    const double max_r = radius * sigma.back();
    std::vector<Match> matches;
    std::vector<int> distance;
    for (int p : points) {
        const MapPoint& mp = map.points[static_cast<std::size_t>(p)];
        const Eigen::Vector3d pc = T_cw * mp.position;
        if (pc.z() < 0.05) continue;
        const Eigen::Vector2d uv = camera.project(pc);
        if (uv.x() < 0 || uv.y() < 0 || uv.x() >= camera.width || uv.y() >= camera.height) continue;
        int best = std::numeric_limits<int>::max(), second = best, best_i = -1;
        const int x0 = std::max(0, static_cast<int>((uv.x() - max_r) / kCell));
        const int x1 = std::min(cols - 1, static_cast<int>((uv.x() + max_r) / kCell));
        const int y0 = std::max(0, static_cast<int>((uv.y() - max_r) / kCell));
        const int y1 = std::min(rows - 1, static_cast<int>((uv.y() + max_r) / kCell));
        for (int gy = y0; gy <= y1; ++gy)
            for (int gx = x0; gx <= x1; ++gx)
                for (int i : grid[static_cast<std::size_t>(gy * cols + gx)]) {
                    const cv::KeyPoint& k = frame.keypoints[static_cast<std::size_t>(i)];
                    const double r = radius * sigma[static_cast<std::size_t>(k.octave)];
                    if (std::hypot(k.pt.x - uv.x(), k.pt.y - uv.y()) > r) continue;
                    const int d =
                        static_cast<int>(cv::norm(mp.descriptor, frame.descriptors.row(i), cv::NORM_HAMMING));
                    if (d < best)
                        second = best, best = d, best_i = i;
                    else if (d < second)
                        second = d;
                }
        if (best_i < 0 || best > max_distance || best > 0.9 * second) continue;
        matches.push_back({p, best_i});
        distance.push_back(best);
    }
    return unique_keypoints(matches, distance, frame.size());
}

std::vector<Match> match_brute_force(const cv::Mat& query, const cv::Mat& train, int max_distance,
                                     double ratio) {
    std::vector<Match> matches;
    std::vector<int> distance;
    if (query.empty() || train.rows < 2) return matches;
    std::vector<std::vector<cv::DMatch>> knn;
    cv::BFMatcher(cv::NORM_HAMMING).knnMatch(query, train, knn, 2);
    for (const auto& m : knn) {
        if (m.size() < 2 || m[0].distance > max_distance || m[0].distance > ratio * m[1].distance) continue;
        // Stored as (train row, query row) so that unique_keypoints keeps each train row once.
        matches.push_back({m[0].queryIdx, m[0].trainIdx});
        distance.push_back(static_cast<int>(m[0].distance));
    }
    std::vector<Match> unique = unique_keypoints(matches, distance, static_cast<std::size_t>(train.rows));
    for (Match& m : unique)
        std::swap(m.point, m.keypoint); // back to (train, query)
    return unique;
}

std::vector<Match> consistent_rotation(const std::vector<Match>& matches,
                                       const std::vector<cv::KeyPoint>& train,
                                       const std::vector<cv::KeyPoint>& query) {
    constexpr int kBins = 30;
    std::vector<int> bin(matches.size());
    std::array<int, kBins> count{};
    for (std::size_t i = 0; i < matches.size(); ++i) {
        float turn = train[static_cast<std::size_t>(matches[i].point)].angle -
                     query[static_cast<std::size_t>(matches[i].keypoint)].angle;
        if (turn < 0) turn += 360;
        bin[i] = std::min(kBins - 1, static_cast<int>(turn * kBins / 360));
        ++count[static_cast<std::size_t>(bin[i])];
    }
    // The three fullest bins (ORB-SLAM's ComputeThreeMaxima): ranked by count, then by bin.
    std::array<int, kBins> order{};
    for (int b = 0; b < kBins; ++b)
        order[static_cast<std::size_t>(b)] = b;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return count[static_cast<std::size_t>(a)] > count[static_cast<std::size_t>(b)];
    });
    std::array<bool, kBins> keep{};
    const int fullest = count[static_cast<std::size_t>(order[0])];
    for (int k = 0; k < 3; ++k) {
        const int b = order[static_cast<std::size_t>(k)];
        keep[static_cast<std::size_t>(b)] =
            count[static_cast<std::size_t>(b)] > 0 && 10 * count[static_cast<std::size_t>(b)] >= fullest;
    }
    std::vector<Match> out;
    for (std::size_t i = 0; i < matches.size(); ++i)
        if (keep[static_cast<std::size_t>(bin[i])]) out.push_back(matches[i]);
    return out;
}

std::vector<Match> match_by_nodes(const cv::Mat& query, const FeatureVector& query_nodes,
                                  const cv::Mat& train, const FeatureVector& train_nodes,
                                  const std::vector<char>& usable, int max_distance, double ratio) {
    constexpr int kBits = 256;  // more than any Hamming distance of two 32-byte descriptors
    std::vector<Match> matches; // (query row, train row) until unique_keypoints has kept each train row once
    std::vector<int> distance;
    auto q = query_nodes.begin();
    auto t = train_nodes.begin();
    while (q != query_nodes.end() && t != train_nodes.end()) {
        if (q->first < t->first) {
            ++q;
            continue;
        }
        if (t->first < q->first) {
            ++t;
            continue;
        }
        for (const int row : q->second) {
            int best = kBits, second = kBits, best_t = -1;
            for (const int tr : t->second) {
                if (!usable[static_cast<std::size_t>(tr)]) continue;
                const int d = cv::hal::normHamming(query.ptr<std::uint8_t>(row), train.ptr<std::uint8_t>(tr),
                                                   query.cols);
                if (d < best)
                    second = best, best = d, best_t = tr;
                else if (d < second)
                    second = d;
            }
            if (best_t < 0 || best > max_distance || best > ratio * second) continue;
            matches.push_back({row, best_t});
            distance.push_back(best);
        }
        ++q, ++t;
    }
    std::vector<Match> unique = unique_keypoints(matches, distance, static_cast<std::size_t>(train.rows));
    for (Match& m : unique)
        std::swap(m.point, m.keypoint); // to (train, query)
    return unique;
}

} // namespace slamfuse::algorithms::orb
