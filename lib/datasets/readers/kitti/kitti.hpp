#pragma once
// KITTI, both layouts, told apart by the folder:
//  - raw:      DATE/DATE_drive_NNNN_sync/ with image_00..03/, velodyne_points/, oxts/ (each with data/ and
//              timestamps.txt) and calib_cam_to_cam.txt, calib_velo_to_cam.txt, calib_imu_to_velo.txt in
//              DATE/. Body frame = the OXTS/IMU frame; ground truth = OXTS poses (oxts.hpp), of the body.
//  - odometry: dataset/sequences/NN/ with image_0..3/, velodyne/ (optional), calib.txt, times.txt, and
//              dataset/poses/NN.txt. Body frame = the rectified left gray camera (cam0); ground truth =
//              poses/NN.txt, which are cam0 poses in the frame of the first cam0.
// Cameras are the rectified images (distortion "none", intrinsics from P_rect / P_i); the right camera of
// each pair sits at x = baseline in the left one's frame.
#include "datasets/common/convert.hpp"

namespace slamfuse::datasets {

enum class KittiLayout { Raw, Odometry };

struct KittiOptions {
    std::string path;
    bool lidar = true;  // convert velodyne scans when present
    bool images = true; // convert camera images when present
};

KittiLayout detect_kitti_layout(const std::string& path); // throws DatasetError if neither
ConvertReport convert_kitti(const KittiOptions& options, ConvertContext& out);

} // namespace slamfuse::datasets
