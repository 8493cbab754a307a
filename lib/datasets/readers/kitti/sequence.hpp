#pragma once
// What a KITTI folder holds, found before anything is written: the plan the converter follows.
#include "datasets/common/convert.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/readers/kitti/kitti.hpp"
#include "datasets/readers/kitti/oxts.hpp"

#include <cstdint>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace slamfuse::datasets {

struct KittiCamera {
    int index = 0;                  // 0, 1: gray pair; 2, 3: colour pair
    std::string name;               // its folder: image_00 (raw) or image_0 (odometry)
    std::vector<std::string> files; // one per frame
    std::vector<std::int64_t> stamps;
    stream::PixelFormat format;
    std::vector<double> P; // 3x4 rectified projection
};

struct KittiSequence {
    KittiLayout layout;
    std::string name;
    std::size_t frames = 0;
    std::vector<KittiCamera> cameras;
    std::vector<std::string> scans;
    std::vector<std::int64_t> scan_stamps;
    std::vector<double> scan_period_s; // per scan, from timestamps_start/end
    std::vector<std::int64_t> gt_stamps;
    std::vector<Eigen::Isometry3d> gt;
    std::vector<OxtsPacket> oxts;                                  // raw layout: also an IMU at 10 Hz
    Eigen::Isometry3d T_cam0_velo = Eigen::Isometry3d::Identity(); // rectified cam0 <- velodyne
    Eigen::Isometry3d T_body_cam0 = Eigen::Isometry3d::Identity();
};

/// DATE/DATE_drive_NNNN_sync/: frames from timestamps.txt of oxts/, image_0x/, velodyne_points/ (all
/// the same count); ground truth and IMU from OXTS.
KittiSequence plan_raw_drive(const KittiOptions& options);
/// dataset/sequences/NN/: frames from image_N/ and velodyne/, stamps from times.txt, ground truth from
/// dataset/poses/NN.txt; a missing times.txt, Tr or poses file is a warning.
KittiSequence plan_odometry_sequence(const KittiOptions& options, ConvertReport& report);

/// Throws DatasetError naming `path` unless `have` == `want` ("N what, expected M (one per frame)").
void require_count(std::size_t have, std::size_t want, const std::string& path, const std::string& what);

/// Counts that must agree across a sequence's folders: the first one sets the frame count.
class FrameCount {
  public:
    void agree(std::size_t n, const std::string& path, const std::string& what);
    bool known() const { return known_; }
    std::size_t value() const { return n_; }

  private:
    bool known_ = false;
    std::size_t n_ = 0;
};

} // namespace slamfuse::datasets
