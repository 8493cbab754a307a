#include "algorithms/camera/rgbd_odometry/odometry.hpp"

#include "algorithms/camera/cv_pose.hpp"

#include <cmath>
#include <stdexcept>

namespace slamfuse::algorithms::rgbd_odometry {

using camera::from_cv;
using camera::RgbdCamera;
using camera::RgbdFrame;
using camera::to_cv;
using camera::Tracked;
using camera::unusable_reason;

namespace {

constexpr double kDeg = M_PI / 180;

/// Depth for OpenCV: NaN where there is no measurement (0 would be a point at the camera centre).
cv::Mat nan_invalid(const cv::Mat& depth) {
    cv::Mat d = depth.clone();
    d.setTo(std::numeric_limits<float>::quiet_NaN(), depth <= 0);
    return d;
}

cv::Ptr<cv::rgbd::Odometry> make_odometry(const OdometryConfig& c, const cv::Mat& K) {
    const auto min_d = static_cast<float>(c.min_depth), max_d = static_cast<float>(c.max_depth),
               diff = static_cast<float>(c.max_depth_diff), part = static_cast<float>(c.max_points_part);
    cv::Ptr<cv::rgbd::Odometry> odometry;
    if (c.method == "rgbd") {
        auto o = cv::rgbd::RgbdOdometry::create(K, min_d, max_d, diff, std::vector<int>(),
                                                std::vector<float>(), part);
        o->setMaxTranslation(c.max_translation);
        o->setMaxRotation(c.max_rotation_deg);
        odometry = o;
    } else if (c.method == "icp") {
        auto o = cv::rgbd::ICPOdometry::create(K, min_d, max_d, diff, part);
        o->setMaxTranslation(c.max_translation);
        o->setMaxRotation(c.max_rotation_deg);
        odometry = o;
    } else if (c.method == "rgbd-icp") {
        auto o = cv::rgbd::RgbdICPOdometry::create(K, min_d, max_d, diff, part);
        o->setMaxTranslation(c.max_translation);
        o->setMaxRotation(c.max_rotation_deg);
        odometry = o;
    } else { // fast-icp: KinFu's projective point-to-plane ICP; limits checked by track()
        auto o = cv::rgbd::FastICPOdometry::create(K, diff);
        o->setMaxDistDiff(static_cast<float>(c.max_depth_diff));
        odometry = o;
    }
    return odometry;
}

} // namespace

KeyframeOdometry::KeyframeOdometry(const OdometryConfig& config, const RgbdCamera& camera)
    : config_(config), odometry_(make_odometry(config, camera.K)) {}

bool KeyframeOdometry::photometric() const {
    return config_.method == "rgbd" || config_.method == "rgbd-icp";
}

void KeyframeOdometry::make_keyframe(const cv::Ptr<cv::rgbd::OdometryFrame>& frame,
                                     const Eigen::Isometry3d& T_world_frame) {
    keyframe_ = frame;
    keyframe_id_ = static_cast<std::uint64_t>(frame->ID);
    T_world_kf_ = T_world_frame;
    T_kf_last_ = Eigen::Isometry3d::Identity();
}

KeyframeOdometry::Attempt KeyframeOdometry::align(const cv::Ptr<cv::rgbd::OdometryFrame>& frame,
                                                  const cv::Ptr<cv::rgbd::OdometryFrame>& dst,
                                                  const Eigen::Isometry3d& guess,
                                                  const std::string& dst_name) const {
    Attempt a;
    cv::Mat Rt;
    bool ok = false;
    try {
        cv::Ptr<cv::rgbd::OdometryFrame> src = frame, to = dst; // compute() takes them by non-const reference
        ok = odometry_->compute(src, to, Rt, to_cv(guess));
    } catch (const cv::Exception& e) {
        a.failure = std::string("OpenCV odometry failed: ") + e.err;
        return a;
    }
    if (!ok || Rt.empty() || !cv::checkRange(Rt)) {
        a.failure = "odometry did not converge against " + dst_name;
        return a;
    }
    // OpenCV composes its increments onto the guess without re-orthonormalising: tolerate rounding, and
    // take the nearest rotation so that the error does not grow frame after frame.
    Eigen::Isometry3d T = from_cv(Rt);
    if (!(T.linear().transpose() * T.linear()).isIdentity(1e-3)) {
        a.failure = "odometry against " + dst_name + " gave no rotation matrix";
        return a;
    }
    T.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
    const double moved = T.translation().norm();
    const double turned = Eigen::AngleAxisd(T.linear()).angle();
    if (moved > config_.max_translation || turned > config_.max_rotation_deg * kDeg) {
        a.failure = "implausible motion from " + dst_name + ": " + std::to_string(moved) + " m, " +
                    std::to_string(turned / kDeg) + " deg";
        return a;
    }
    // A result far from the prediction (the last pose moved on by the last motion) is a failure; after
    // lost frames, or before a first motion is measured, the prediction means little and is not checked.
    const Eigen::Isometry3d jump = guess.inverse() * T;
    const double jump_angle = Eigen::AngleAxisd(jump.linear()).angle();
    if (lost_ == 0 && (velocity_known_ || !config_.motion_model) &&
        (jump.translation().norm() > config_.max_jump || jump_angle > config_.max_jump_deg * kDeg)) {
        a.failure = "odometry against " + dst_name + " jumped " + std::to_string(jump.translation().norm()) +
                    " m, " + std::to_string(jump_angle / kDeg) + " deg from the prediction";
        return a;
    }
    a.T_dst_frame = T;
    return a;
}

Tracked KeyframeOdometry::track(const RgbdFrame& frame) {
    Tracked out;
    const auto lose = [&](std::string reason) {
        out.lost_reason = std::move(reason);
        if (++lost_ >= config_.max_lost && keyframe_) { // start afresh at the next usable frame
            keyframe_.release();
            recent_.clear();
            reinitialise_ = true;
            out.lost_reason +=
                "; " + std::to_string(lost_) + " frames lost, the next usable one starts afresh";
        }
        return out;
    };
    const std::string unusable =
        unusable_reason(frame, config_.min_valid_depth, photometric(), config_.min_texture);
    if (!unusable.empty()) return lose(unusable);

    // FastICPOdometry bilateral-filters the depth first, which NaN would spread: it takes 0 for none.
    cv::Mat depth = config_.method == "fast-icp" ? frame.depth : nan_invalid(frame.depth);
    cv::Mat mask = (depth > config_.min_depth) & (depth < config_.max_depth);
    cv::Ptr<cv::rgbd::OdometryFrame> current =
        cv::rgbd::OdometryFrame::create(frame.gray, depth, mask, cv::Mat(), static_cast<int>(frame.frame_id));
    const Eigen::Isometry3d T_world_last = T_world_kf_ * T_kf_last_;
    if (!keyframe_) {
        // The first frame, or a fresh start after lost ones: the camera is assumed where it was last seen.
        make_keyframe(current, T_world_last);
        recent_ = {{current, T_world_last}};
        velocity_ = Eigen::Isometry3d::Identity();
        velocity_known_ = false;
        out.T_world_camera = T_world_last;
        out.keyframe = true;
        out.reinitialised = reinitialise_;
        out.note =
            "keyframe " + std::to_string(frame.frame_id) + (reinitialise_ ? " (fresh start)" : " (first)");
        reinitialise_ = false;
        lost_ = 0;
        return out;
    }
    // Guess: the last pose moved on by the last motion (constant velocity) once for this frame and once
    // for each lost one since, relative to the keyframe. (OpenCV also refuses a result further than
    // max_translation / max_rotation from the guess: a guess stuck at the last tracked pose would lose
    // every later frame of a moving camera.)
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    if (config_.motion_model)
        for (int i = 0; i <= lost_; ++i)
            step = step * velocity_;
    const Attempt against_kf =
        align(current, keyframe_, T_kf_last_ * step, "keyframe " + std::to_string(keyframe_id_));
    std::optional<Eigen::Isometry3d> T_world_frame;
    std::string failures; // why the keyframe (and any fallback) failed
    if (against_kf.T_dst_frame) {
        T_world_frame = T_world_kf_ * *against_kf.T_dst_frame;
    } else {
        failures = against_kf.failure;
        const Eigen::Isometry3d T_world_guess = T_world_last * step;
        for (const Recent& r : recent_) {
            if (r.frame == keyframe_) continue;
            const Attempt a = align(current, r.frame, r.T_world.inverse() * T_world_guess,
                                    "frame " + std::to_string(r.frame->ID));
            if (a.T_dst_frame) {
                T_world_frame = r.T_world * *a.T_dst_frame;
                break;
            }
            failures += "; " + a.failure;
        }
        if (!T_world_frame) return lose(failures);
    }
    const Eigen::Isometry3d T_kf_frame = T_world_kf_.inverse() * *T_world_frame;
    // After lost frames the result spans the gap: the motion of one frame stays the last one measured.
    if (lost_ == 0) {
        velocity_ = T_kf_last_.inverse() * T_kf_frame;
        velocity_known_ = true;
    }
    lost_ = 0;
    T_kf_last_ = T_kf_frame;
    recent_.insert(recent_.begin(), {current, *T_world_frame});
    if (recent_.size() > 2) recent_.pop_back();
    out.T_world_camera = T_world_frame;
    const double moved = T_kf_frame.translation().norm();
    const double turned = Eigen::AngleAxisd(T_kf_frame.linear()).angle();
    if (!failures.empty() || moved > config_.kf_translation || turned > config_.kf_rotation_deg * kDeg) {
        out.keyframe = true;
        out.note = "keyframe " + std::to_string(frame.frame_id) + " (" + std::to_string(moved) + " m, " +
                   std::to_string(turned / kDeg) + " deg from keyframe " + std::to_string(keyframe_id_);
        out.note += failures.empty() ? ")" : "; tracked against a recent frame after: " + failures + ")";
        make_keyframe(current, *out.T_world_camera);
    }
    return out;
}

} // namespace slamfuse::algorithms::rgbd_odometry
