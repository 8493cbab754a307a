#pragma once
// The tracker: each frame's pose by PnP + RANSAC against the local map (the points of the last few
// keyframes, matched by projection from a constant-velocity prediction), keyframes when too few of the
// reference keyframe's points are still tracked, a sliding-window bundle adjustment at each keyframe,
// and, once lost, relocalisation: the keyframes most like the frame by place recognition (places.hpp),
// each tried by descriptor matching and PnP, as ORB-SLAM relocalises.
#include "algorithms/camera/orb/bundle.hpp"
#include "algorithms/camera/orb/config.hpp"
#include "algorithms/camera/orb/frame.hpp"
#include "algorithms/camera/orb/map.hpp"
#include "algorithms/camera/orb/places.hpp"
#include "algorithms/camera/orb/pose.hpp"
#include "stream/records.hpp"

#include <optional>

namespace slamfuse::algorithms::orb {

struct TrackResult {
    std::optional<Eigen::Isometry3d> T_wc; // the camera in the world (the first keyframe's camera)
    std::vector<stream::Event> events;
};

class Odometry {
  public:
    /// `bf`: fx times the (virtual) baseline of the depth term, 0 for monocular (no depth).
    Odometry(const OrbConfig& config, const Pinhole& camera, const std::vector<double>& sigma, double bf,
             bool monocular);
    TrackResult track(Frame frame);
    /// A frame that could not be used at all (no image, wrong size, no depth record).
    TrackResult unusable(const std::string& why);
    const Map& map() const { return map_; }

  private:
    enum class State { Uninitialised, Tracking, Lost };
    TrackResult initialise(Frame& frame);
    TrackResult initialise_mono(Frame& frame);
    TrackResult track_local(Frame& frame);
    TrackResult relocalise(Frame& frame);
    /// The frame's pose against one keyframe's map points: descriptor matches under the same vocabulary
    /// node (`features`: the frame's direct index; ratio test), PnP + RANSAC,
    /// then matches by projection from that pose and PnP again; with its inlier (point, keypoint) pairs.
    std::optional<std::pair<PoseEstimate, std::vector<std::pair<int, int>>>>
    pose_against_keyframe(const Frame& frame, const FeatureVector& features, int keyframe) const;
    /// Accepts T_cw for the frame with its inlier (point, keypoint) matches; adds a keyframe when
    /// `keyframe` is set or the keyframe rule says so.
    TrackResult accept(Frame& frame, const Eigen::Isometry3d& T_cw,
                       const std::vector<std::pair<int, int>>& inliers, TrackResult result,
                       bool keyframe = false);
    void add_keyframe(Frame& frame, const Eigen::Isometry3d& T_cw,
                      const std::vector<std::pair<int, int>>& inliers, TrackResult& result);
    TrackResult lose(const std::string& why);

    OrbConfig config_;
    Pinhole camera_;
    std::vector<double> sigma_;
    BundleSettings bundle_;
    bool mono_;
    State state_ = State::Uninitialised;
    bool reported_uninitialised_ = false;
    Map map_;
    PlaceDatabase places_;
    Eigen::Isometry3d T_last_ = Eigen::Isometry3d::Identity(); // T_cw of the last tracked frame
    Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();
    int since_keyframe_ = 0;
    std::optional<Frame> mono_reference_;
    int mono_reference_age_ = 0;
};

} // namespace slamfuse::algorithms::orb
