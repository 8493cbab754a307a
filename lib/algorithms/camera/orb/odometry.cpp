#include "algorithms/camera/orb/odometry.hpp"

#include "algorithms/camera/orb/matching.hpp"
#include "algorithms/camera/orb/pose.hpp"
#include "algorithms/camera/orb/two_view.hpp"

#include <algorithm>

namespace slamfuse::algorithms::orb {

namespace {

struct Correspondences {
    std::vector<Eigen::Vector3d> world;
    std::vector<Eigen::Vector2d> pixel;
    std::vector<double> sigma;
};

Correspondences gather(const Map& map, const Frame& frame, const std::vector<Match>& matches,
                       const std::vector<double>& sigma) {
    Correspondences c;
    for (const Match& m : matches) {
        const cv::KeyPoint& k = frame.keypoints[static_cast<std::size_t>(m.keypoint)];
        c.world.push_back(map.points[static_cast<std::size_t>(m.point)].position);
        c.pixel.emplace_back(k.pt.x, k.pt.y);
        c.sigma.push_back(sigma[static_cast<std::size_t>(k.octave)]);
    }
    return c;
}

std::vector<std::pair<int, int>> inlier_pairs(const std::vector<Match>& matches,
                                              const std::vector<char>& inlier) {
    std::vector<std::pair<int, int>> out;
    for (std::size_t i = 0; i < matches.size(); ++i)
        if (inlier[i]) out.emplace_back(matches[i].point, matches[i].keypoint);
    return out;
}

stream::Event event(stream::EventKind kind, std::string message) {
    return {kind, std::move(message)};
}

} // namespace

Odometry::Odometry(const OrbConfig& config, const Pinhole& camera, const std::vector<double>& sigma,
                   double bf, bool monocular)
    : config_(config), camera_(camera), sigma_(sigma), mono_(monocular) {
    bundle_.window = config.ba_window;
    bundle_.iterations = config.ba_iterations;
    bundle_.bf = bf;
    bundle_.min_fixed = monocular ? 2 : 1;
}

TrackResult Odometry::unusable(const std::string& why) {
    return lose(why);
}

TrackResult Odometry::lose(const std::string& why) {
    TrackResult r;
    if (state_ == State::Tracking) {
        state_ = State::Lost;
        r.events.push_back(event(stream::EventKind::TrackingLost, why));
    } else if (state_ == State::Uninitialised && !reported_uninitialised_) {
        reported_uninitialised_ = true;
        r.events.push_back(event(stream::EventKind::TrackingLost, "not initialised: " + why));
    }
    return r;
}

TrackResult Odometry::track(Frame frame) {
    if (static_cast<int>(frame.size()) < config_.min_inliers)
        return lose("only " + std::to_string(frame.size()) + " ORB features");
    switch (state_) {
    case State::Uninitialised:
        return mono_ ? initialise_mono(frame) : initialise(frame);
    case State::Tracking:
        return track_local(frame);
    case State::Lost:
        return relocalise(frame);
    }
    return {};
}

TrackResult Odometry::initialise(Frame& frame) {
    const int with_depth = static_cast<int>(
        std::count_if(frame.depth.begin(), frame.depth.end(), [](double z) { return z > 0; }));
    if (with_depth < std::max(50, 2 * config_.min_inliers))
        return lose("only " + std::to_string(with_depth) + " features with depth");
    TrackResult r;
    state_ = State::Tracking;
    add_keyframe(frame, Eigen::Isometry3d::Identity(), {}, r);
    r.events.insert(r.events.begin(),
                    event(stream::EventKind::Initialised, std::to_string(with_depth) + " points with depth"));
    r.T_wc = Eigen::Isometry3d::Identity();
    return r;
}

TrackResult Odometry::initialise_mono(Frame& frame) {
    if (!mono_reference_ || ++mono_reference_age_ > 30) {
        mono_reference_ = std::move(frame);
        mono_reference_age_ = 0;
        return {};
    }
    TwoView tv;
    const TwoViewStatus status = two_view(*mono_reference_, frame, camera_, config_, tv);
    if (status == TwoViewStatus::FewMatches) {
        mono_reference_ = std::move(frame);
        mono_reference_age_ = 0;
        return {};
    }
    if (status == TwoViewStatus::LowParallax) return {};
    // Scale: the median depth of the first view's points is 1.
    std::vector<double> z;
    for (const auto& X : tv.points)
        z.push_back(X.z());
    std::nth_element(z.begin(), z.begin() + static_cast<long>(z.size() / 2), z.end());
    const double s = 1.0 / z[z.size() / 2];
    Frame& a = *mono_reference_;
    Keyframe k0{Eigen::Isometry3d::Identity(), a.keypoints, a.descriptors, a.u_right,
                std::vector<int>(a.size(), -1)};
    Eigen::Isometry3d T1 = tv.T_ba;
    T1.translation() *= s;
    Keyframe k1{T1, frame.keypoints, frame.descriptors, frame.u_right, std::vector<int>(frame.size(), -1)};
    for (std::size_t i = 0; i < tv.points.size(); ++i) {
        const int id = static_cast<int>(map_.points.size());
        map_.points.push_back(
            {tv.points[i] * s, frame.descriptors.row(tv.pairs[i].second).clone(), 2, false});
        k0.point[static_cast<std::size_t>(tv.pairs[i].first)] = id;
        k1.point[static_cast<std::size_t>(tv.pairs[i].second)] = id;
    }
    map_.keyframes.push_back(std::move(k0));
    map_.keyframes.push_back(std::move(k1));
    bundle_adjust(map_, camera_, sigma_, bundle_);
    state_ = State::Tracking;
    T_last_ = map_.keyframes.back().T_cw;
    velocity_ = Eigen::Isometry3d::Identity();
    since_keyframe_ = 0;
    mono_reference_.reset();
    TrackResult r;
    r.events.push_back(
        event(stream::EventKind::Initialised,
              "two views, " + std::to_string(tv.points.size()) + " points (scale: median depth 1)"));
    r.events.push_back(event(stream::EventKind::Keyframe, "keyframe 1"));
    r.T_wc = T_last_.inverse();
    return r;
}

TrackResult Odometry::track_local(Frame& frame) {
    const Eigen::Isometry3d T_pred = velocity_ * T_last_;
    const std::vector<int> local = map_.local_points(config_.local_keyframes);
    for (double widen : {1.0, 4.0}) {
        const std::vector<Match> matches =
            match_by_projection(map_, local, frame, camera_, T_pred, widen * config_.search_radius,
                                config_.match_distance, sigma_);
        const Correspondences c = gather(map_, frame, matches, sigma_);
        if (const auto e = estimate_pose(c.world, c.pixel, c.sigma, camera_, config_.ransac_px,
                                         config_.min_inliers, T_pred)) {
            // A second pass from the estimated pose finds the points the prediction missed.
            const std::vector<Match> more =
                match_by_projection(map_, local, frame, camera_, e->T_cw, config_.search_radius / 2,
                                    config_.match_distance, sigma_);
            const Correspondences c2 = gather(map_, frame, more, sigma_);
            const auto e2 = estimate_pose(c2.world, c2.pixel, c2.sigma, camera_, config_.ransac_px,
                                          config_.min_inliers, e->T_cw);
            if (e2 && e2->inliers >= e->inliers)
                return accept(frame, e2->T_cw, inlier_pairs(more, e2->inlier), {});
            return accept(frame, e->T_cw, inlier_pairs(matches, e->inlier), {});
        }
    }
    return lose("fewer than " + std::to_string(config_.min_inliers) + " PnP inliers against the local map");
}

TrackResult Odometry::relocalise(Frame& frame) {
    std::vector<cv::Mat> keyframes;
    keyframes.reserve(map_.keyframes.size());
    for (const Keyframe& kf : map_.keyframes)
        keyframes.push_back(kf.descriptors);
    places_.update(keyframes);
    FeatureVector features;
    const std::vector<Place> places = places_.query(frame.descriptors, config_.reloc_candidates, &features);
    for (const Place& place : places) {
        if (place.score < 0.75 * places.front().score) break; // as ORB-SLAM: only those near the best
        const auto found = pose_against_keyframe(frame, features, place.keyframe);
        if (!found) continue;
        state_ = State::Tracking;
        T_last_ = found->first.T_cw; // and so no velocity
        TrackResult r;
        r.events.push_back(
            event(stream::EventKind::Relocalised, "against keyframe " + std::to_string(place.keyframe) +
                                                      " (place score " + std::to_string(place.score) + "), " +
                                                      std::to_string(found->first.inliers) + " inliers"));
        // Always a keyframe: the local map tracked next is the newest keyframes, and without this one
        // they could all lie at the place where tracking was lost, not at the place found.
        return accept(frame, found->first.T_cw, found->second, std::move(r), true);
    }
    return lose("relocalisation failed");
}

std::optional<std::pair<PoseEstimate, std::vector<std::pair<int, int>>>>
Odometry::pose_against_keyframe(const Frame& frame, const FeatureVector& features, int keyframe) const {
    const Keyframe& kf = map_.keyframes[static_cast<std::size_t>(keyframe)];
    // The keyframe's keypoints with a map point, matched to the frame's under the same vocabulary node.
    std::vector<char> mapped(kf.point.size(), 0);
    for (std::size_t i = 0; i < kf.point.size(); ++i)
        mapped[i] = kf.point[i] >= 0 && !map_.points[static_cast<std::size_t>(kf.point[i])].bad;
    std::vector<Match> matches =
        match_by_nodes(frame.descriptors, features, kf.descriptors, places_.features(keyframe), mapped,
                       config_.match_distance, config_.match_ratio);
    matches = consistent_rotation(matches, kf.keypoints, frame.keypoints);
    // A candidate needs 15 matches to be tried and then only a few RANSAC inliers (10), as in ORB-SLAM:
    // the descriptor matches of a frame seen from elsewhere are few and mostly wrong; the passes by
    // projection below gather the matches, and reloc_inliers decides.
    constexpr int kCandidateMatches = 15, kCandidateInliers = 10;
    if (static_cast<int>(matches.size()) < kCandidateMatches) return std::nullopt;
    for (Match& m : matches)
        m.point = kf.point[static_cast<std::size_t>(m.point)];
    const Correspondences c = gather(map_, frame, matches, sigma_);
    auto e = estimate_pose(c.world, c.pixel, c.sigma, camera_, config_.ransac_px, kCandidateInliers);
    if (!e) return std::nullopt;
    // More matches by projection from that pose, as ORB-SLAM's two searches: a coarse one (radius
    // search_radius, Hamming distance up to 100) repeated from each better pose while it gains inliers
    // (at most 3 times), then a fine one (half the radius, distance 64) kept if it gains; against the
    // points of the keyframes around the candidate.
    const int last =
        std::min(static_cast<int>(map_.keyframes.size()) - 1, keyframe + config_.local_keyframes / 2);
    const std::vector<int> local = map_.local_points(config_.local_keyframes, last);
    std::vector<std::pair<int, int>> inliers;
    constexpr int kCoarsePasses = 3, kCoarseDistance = 100, kFineDistance = 64;
    for (int pass = 0; pass <= kCoarsePasses; ++pass) {
        const bool fine = pass == kCoarsePasses;
        const std::vector<Match> more =
            match_by_projection(map_, local, frame, camera_, e->T_cw, config_.search_radius / (fine ? 2 : 1),
                                fine ? kFineDistance : kCoarseDistance, sigma_);
        const Correspondences c2 = gather(map_, frame, more, sigma_);
        auto e2 = estimate_pose(c2.world, c2.pixel, c2.sigma, camera_, config_.ransac_px, kCandidateInliers,
                                e->T_cw);
        if (!e2 || e2->inliers <= static_cast<int>(inliers.size())) {
            if (fine || inliers.empty()) break;
            pass = kCoarsePasses - 1; // the coarse search gains no more: the fine one
            continue;
        }
        inliers = inlier_pairs(more, e2->inlier);
        e = std::move(e2);
    }
    if (static_cast<int>(inliers.size()) < config_.reloc_inliers) return std::nullopt;
    return std::make_pair(std::move(*e), std::move(inliers));
}

TrackResult Odometry::accept(Frame& frame, const Eigen::Isometry3d& T_cw,
                             const std::vector<std::pair<int, int>>& inliers, TrackResult result,
                             bool keyframe) {
    velocity_ = T_cw * T_last_.inverse();
    T_last_ = T_cw;
    ++since_keyframe_;
    const int reference = map_.keyframes.back().tracked();
    const int tracked = static_cast<int>(inliers.size());
    if (keyframe || tracked < config_.keyframe_ratio * reference ||
        since_keyframe_ >= config_.keyframe_interval)
        add_keyframe(frame, T_cw, inliers, result);
    result.T_wc = T_last_.inverse();
    return result;
}

void Odometry::add_keyframe(Frame& frame, const Eigen::Isometry3d& T_cw,
                            const std::vector<std::pair<int, int>>& inliers, TrackResult& result) {
    Keyframe kf{T_cw, frame.keypoints, frame.descriptors, frame.u_right, std::vector<int>(frame.size(), -1)};
    for (const auto& [p, k] : inliers) {
        kf.point[static_cast<std::size_t>(k)] = p;
        MapPoint& mp = map_.points[static_cast<std::size_t>(p)];
        ++mp.observations;
        mp.descriptor = frame.descriptors.row(k).clone();
    }
    int made = 0;
    const Eigen::Isometry3d T_wc = T_cw.inverse();
    for (std::size_t i = 0; i < frame.size(); ++i) {
        if (kf.point[i] >= 0 || !(frame.depth[i] > 0)) continue;
        const Eigen::Vector3d pc =
            camera_.back_project(frame.keypoints[i].pt.x, frame.keypoints[i].pt.y, frame.depth[i]);
        kf.point[i] = static_cast<int>(map_.points.size());
        map_.points.push_back({T_wc * pc, frame.descriptors.row(static_cast<int>(i)).clone(), 1, false});
        ++made;
    }
    map_.keyframes.push_back(std::move(kf));
    const int id = static_cast<int>(map_.keyframes.size()) - 1;
    if (mono_)
        for (int older = id - 1; older >= std::max(0, id - config_.mono_triangulate_keyframes); --older)
            made += triangulate_new(map_, id, older, camera_, config_, sigma_);
    const int dropped = bundle_adjust(map_, camera_, sigma_, bundle_);
    T_last_ = map_.keyframes.back().T_cw;
    since_keyframe_ = 0;
    result.events.push_back(event(stream::EventKind::Keyframe,
                                  "keyframe " + std::to_string(id) + ": " + std::to_string(inliers.size()) +
                                      " tracked, " + std::to_string(made) + " new points, " +
                                      std::to_string(dropped) + " outliers dropped"));
}

} // namespace slamfuse::algorithms::orb
