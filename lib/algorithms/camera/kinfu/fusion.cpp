#include "algorithms/camera/kinfu/fusion.hpp"

#include "algorithms/camera/cv_pose.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamfuse::algorithms::kinfu {

using camera::from_cv;
using camera::RgbdCamera;
using camera::RgbdFrame;
using camera::to_cv;
using camera::to_cv_float;
using camera::Tracked;
using camera::unusable_reason;

namespace {

constexpr double kDeg = M_PI / 180;

/// Median of the valid depth (0 when there is none).
float median_depth(const cv::Mat& depth) {
    std::vector<float> z;
    for (int y = 0; y < depth.rows; y += 4)
        for (int x = 0; x < depth.cols; x += 4)
            if (const float d = depth.at<float>(y, x); d > 0) z.push_back(d);
    if (z.empty()) return 0;
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
    return z[z.size() / 2];
}

} // namespace

Fusion::Fusion(const FusionConfig& config, const RgbdCamera& camera)
    : config_(config), intr_(static_cast<float>(camera.fx), static_cast<float>(camera.fy),
                             static_cast<float>(camera.cx), static_cast<float>(camera.cy)),
      track_intr_(intr_.scale(config.track_level)),
      track_size_(camera.width >> config.track_level, camera.height >> config.track_level) {
    const cv::Mat K = (cv::Mat_<double>(3, 3) << track_intr_.fx, 0, track_intr_.cx, 0, track_intr_.fy,
                       track_intr_.cy, 0, 0, 1);
    icp_ = cv::rgbd::ICPOdometry::create(K, 0.1f, static_cast<float>(config.max_depth),
                                         static_cast<float>(config.icp_dist),
                                         static_cast<float>(config.icp_points));
    icp_->setMaxTranslation(config.max_translation);
    icp_->setMaxRotation(config.max_rotation_deg);
}

void Fusion::integrate(const cv::Mat& depth, const Eigen::Isometry3d& T_world_camera) {
    volume_->integrate(depth, 1.0f, to_cv_float(T_world_camera), intr_);
    ++fused_;
}

Tracked Fusion::track(const RgbdFrame& frame) {
    Tracked out;
    const auto lose = [&](std::string reason) {
        out.lost_reason = std::move(reason);
        if (++lost_ >= config_.max_lost && started_) {
            started_ = false; // the next usable frame starts a fresh volume at the last pose
            reinitialise_ = true;
            out.lost_reason +=
                "; " + std::to_string(lost_) + " frames lost, the next usable one starts afresh";
        }
        return out;
    };
    const std::string unusable = unusable_reason(frame, config_.min_valid_depth, false, 0);
    if (!unusable.empty()) return lose(unusable);
    cv::Mat depth = frame.depth.clone();
    depth.setTo(0, depth > config_.max_depth);

    if (!started_) {
        const float z = median_depth(depth);
        const double s = config_.volume_size;
        Eigen::Isometry3d T_camera_volume = Eigen::Isometry3d::Identity();
        T_camera_volume.translation() = Eigen::Vector3d(-s / 2, -s / 2, std::max(0.0, z - s / 2));
        T_world_volume_ = T_world_last_ * T_camera_volume;
        const float voxel = static_cast<float>(s / config_.resolution);
        volume_ =
            cv::kinfu::makeVolume(cv::kinfu::VolumeType::TSDF, voxel, to_cv_float(T_world_volume_), 0.25f,
                                  static_cast<float>(config_.trunc_dist), config_.max_weight,
                                  static_cast<float>(config_.max_depth), cv::Vec3i::all(config_.resolution));
        integrate(depth, T_world_last_);
        started_ = true;
        velocity_ = Eigen::Isometry3d::Identity();
        out.T_world_camera = T_world_last_;
        out.reinitialised = reinitialise_;
        out.keyframe = true;
        out.note = "volume started at frame " + std::to_string(frame.frame_id);
        reinitialise_ = false;
        lost_ = 0;
        return out;
    }

    // The model seen from the last pose: raycast points in that camera's frame, whose z is a depth map;
    // tracking at pyramid level track_level (every 2^level-th pixel of the frame's depth).
    cv::Mat points, normals;
    volume_->raycast(to_cv_float(T_world_last_), track_intr_, track_size_, points, normals);
    cv::Mat channels[4];
    cv::split(points, channels);
    cv::Mat model = channels[2]; // NaN where the ray met no surface
    const double covered = cv::countNonZero(model > 0) / static_cast<double>(model.total());
    if (covered < config_.min_model)
        return lose("the model covers only " + std::to_string(static_cast<int>(100 * covered)) +
                    "% of the view from the last pose");
    // Point-to-plane ICP of the frame against the model, from the constant-velocity guess
    // (cv::rgbd::FastICPOdometry would ignore the guess; ICPOdometry uses it).
    cv::Mat src;
    cv::resize(depth, src, track_size_, 0, 0, cv::INTER_NEAREST);
    src.setTo(std::numeric_limits<float>::quiet_NaN(), src <= 0);
    const cv::Mat src_mask = src > 0, dst_mask = model > 0;
    const Eigen::Isometry3d guess = lost_ > 0 ? Eigen::Isometry3d::Identity() : velocity_;
    cv::Mat Rt;
    bool ok = false;
    try {
        ok = icp_->compute(cv::Mat(), src, src_mask, cv::Mat(), model, dst_mask, Rt, to_cv(guess));
    } catch (const cv::Exception& e) {
        return lose(std::string("OpenCV ICP failed: ") + e.err);
    }
    if (!ok || Rt.empty() || !cv::checkRange(Rt)) return lose("ICP against the model did not converge");
    Eigen::Isometry3d T_last_frame = from_cv(Rt);
    if (!(T_last_frame.linear().transpose() * T_last_frame.linear()).isIdentity(1e-3))
        return lose("ICP against the model gave no rotation matrix");
    T_last_frame.linear() = Eigen::Quaterniond(T_last_frame.linear()).normalized().toRotationMatrix();
    const double moved = T_last_frame.translation().norm();
    const double turned = Eigen::AngleAxisd(T_last_frame.linear()).angle();
    if (moved > config_.max_translation || turned > config_.max_rotation_deg * kDeg)
        return lose("implausible motion against the model: " + std::to_string(moved) + " m, " +
                    std::to_string(turned / kDeg) + " deg");
    velocity_ = T_last_frame;
    lost_ = 0;
    T_world_last_ = T_world_last_ * T_last_frame;
    integrate(depth, T_world_last_);
    out.T_world_camera = T_world_last_;
    return out;
}

} // namespace slamfuse::algorithms::kinfu
