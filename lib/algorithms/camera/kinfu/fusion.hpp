#pragma once
// kinfu: KinectFusion on the CPU from OpenCV's pieces that Debian's build keeps (cv::kinfu::KinFu::create
// itself is compiled out there, "patented ... excluded in this configuration"):
//   - a TSDF volume (cv::kinfu::makeVolume, VolumeType::TSDF) into which every tracked depth frame is
//     integrated at its pose: each voxel v takes the truncated signed distance
//     sdf = clamp((z_meas(pi(T_cw v)) - z(T_cw v)) / trunc, -1, 1) as a running weighted mean;
//   - the model's surface seen from the last pose, raycast from the volume (zero crossings of the TSDF);
//   - projective point-to-plane ICP of the new depth frame against that raycast surface
//     (cv::rgbd::ICPOdometry, frame as source, the raycast depth as destination, from the constant-velocity
//     guess): Rt = T_last_frame, T_world_frame = T_world_last Rt.
// World = the first camera; the volume is a cube of volume_size metres in front of it.
#include "algorithms/camera/rgbd_frames.hpp"

#include <opencv2/rgbd.hpp>

namespace slamfuse::algorithms::kinfu {

struct FusionConfig {
    double volume_size = 3.0;     // metres, edge of the cube
    int resolution = 128;         // voxels along each edge
    double trunc_dist = 0.05;     // metres, TSDF truncation
    int max_weight = 64;          // frames a voxel averages at most
    double max_depth = 4.0;       // metres; further depth is not fused or tracked
    double icp_dist = 0.1;        // metres, ICP correspondence distance
    double icp_points = 0.1;      // share of the pixels ICP uses per pyramid level
    double max_translation = 0.2; // metres a frame; more is a failure
    double max_rotation_deg = 20; // degrees a frame; more is a failure
    double min_valid_depth = 0.10;
    double min_model = 0.10; // share of the image the raycast model must cover to track against
    int max_lost = 10;       // consecutive lost frames before the volume is reset
    int track_level = 1;     // raycast and ICP on the image halved this many times (0: full size)
};

class Fusion final : public camera::Tracker {
  public:
    Fusion(const FusionConfig& config, const camera::RgbdCamera& camera);
    camera::Tracked track(const camera::RgbdFrame& frame) override;

  private:
    void integrate(const cv::Mat& depth, const Eigen::Isometry3d& T_world_camera);

    FusionConfig config_;
    cv::kinfu::Intr intr_;
    cv::kinfu::Intr track_intr_; // the raycast and ICP's camera at pyramid level track_level
    cv::Size track_size_;
    cv::Ptr<cv::kinfu::Volume> volume_;
    cv::Ptr<cv::rgbd::ICPOdometry> icp_;
    Eigen::Isometry3d T_world_volume_ = Eigen::Isometry3d::Identity(); // the volume's corner
    Eigen::Isometry3d T_world_last_ = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d velocity_ = Eigen::Isometry3d::Identity();
    bool started_ = false, reinitialise_ = false;
    int lost_ = 0, fused_ = 0;
};

} // namespace slamfuse::algorithms::kinfu
