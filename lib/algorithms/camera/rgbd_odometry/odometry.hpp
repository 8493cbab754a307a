#pragma once
// rgbd-odometry: OpenCV's RGB-D odometry (opencv2/rgbd.hpp) frame to keyframe. Each frame is aligned to
// the current keyframe, starting from the previous frame's pose relative to it; when the camera has moved
// more than kf_translation or turned more than kf_rotation from the keyframe, the frame becomes the next
// keyframe. OpenCV's result Rt maps the source frame's points into the destination's, so with the frame as
// source and the keyframe as destination Rt = T_kf_frame and T_world_frame = T_world_kf Rt.
// A result is checked: converged, within max_translation / max_rotation of the destination, and within
// max_jump / max_jump_rotation of the constant-velocity prediction. A frame that fails against the
// keyframe is tried again against the last two tracked frames that are not the keyframe (smaller,
// different baselines: OpenCV's Gauss-Newton seldom falls into a wrong minimum on all); when one passes,
// the frame becomes the new keyframe. Only a frame that fails them all is lost.
#include "algorithms/camera/rgbd_frames.hpp"

#include <opencv2/rgbd.hpp>

#include <vector>

namespace slamfuse::algorithms::rgbd_odometry {

struct OdometryConfig {
    std::string method = "rgbd"; // rgbd (photometric), icp, fast-icp, rgbd-icp (photometric + ICP)
    double min_depth = 0.3, max_depth = 4.0; // metres; depth outside is ignored
    double max_depth_diff = 0.07;            // metres; correspondences further apart in depth are rejected
    double max_points_part = 0.07;           // share of the pixels used per pyramid level (rgbd, icp)
    double max_translation = 0.3;            // metres frame to keyframe; more is a failure
    double max_rotation_deg = 30;            // degrees frame to keyframe; more is a failure
    double kf_translation = 0.10;            // metres from the keyframe that make a new keyframe
    double kf_rotation_deg = 8;              // degrees from the keyframe that make a new keyframe
    double max_jump = 0.05;                  // metres between result and constant-velocity prediction
    double max_jump_deg = 5;                 // degrees between result and prediction
    bool motion_model = true;                // predict with the last motion (else: the last pose)
    int max_lost = 10;                       // consecutive lost frames before starting afresh
    double min_valid_depth = 0.10;           // share of pixels with depth for a frame to be used
    double min_texture = 0.02;               // share of textured pixels (photometric methods)
};

class KeyframeOdometry final : public camera::Tracker {
  public:
    KeyframeOdometry(const OdometryConfig& config, const camera::RgbdCamera& camera);
    camera::Tracked track(const camera::RgbdFrame& frame) override;

  private:
    /// T_dst_frame of `frame` aligned to `dst` from `guess` (T_dst_frame predicted), or why it failed.
    struct Attempt {
        std::optional<Eigen::Isometry3d> T_dst_frame;
        std::string failure;
    };
    Attempt align(const cv::Ptr<cv::rgbd::OdometryFrame>& frame, const cv::Ptr<cv::rgbd::OdometryFrame>& dst,
                  const Eigen::Isometry3d& guess, const std::string& dst_name) const;
    bool photometric() const;
    void make_keyframe(const cv::Ptr<cv::rgbd::OdometryFrame>& frame, const Eigen::Isometry3d& T_world_frame);

    OdometryConfig config_;
    cv::Ptr<cv::rgbd::Odometry> odometry_;
    cv::Ptr<cv::rgbd::OdometryFrame> keyframe_;
    struct Recent {
        cv::Ptr<cv::rgbd::OdometryFrame> frame;
        Eigen::Isometry3d T_world;
    };
    std::vector<Recent> recent_; // the last two tracked frames, newest first (the fallback destinations)
    std::uint64_t keyframe_id_ = 0;
    Eigen::Isometry3d T_world_kf_ = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d T_kf_last_ = Eigen::Isometry3d::Identity(); // last tracked frame
    Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();  // T_prev_last of the last two tracked
    bool velocity_known_ = false; // measured since the start: until then no prediction to check against
    int lost_ = 0;
    bool reinitialise_ = false;
};

} // namespace slamfuse::algorithms::rgbd_odometry
