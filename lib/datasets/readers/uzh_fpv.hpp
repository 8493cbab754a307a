#pragma once
// UZH-FPV, text layout: left_images.txt and right_images.txt (`id timestamp path`), imu.txt
// (`id timestamp wx wy wz ax ay az`), groundtruth.txt (`[id] timestamp tx ty tz qx qy qz qw`), and the
// Kalibr camchain-imucam yaml (cam0/cam1: intrinsics, distortion, resolution, T_cam_imu). Body frame =
// the IMU; T_body_cam = T_cam_imu^-1. A frame is one stereo pair (equal counts and stamps), or one left
// image when there is no right_images.txt. Event data is not read.
#include "datasets/common/convert.hpp"

namespace slamfuse::datasets {

struct UzhFpvOptions {
    std::string path;
    std::string calibration; // camchain yaml; default: the one *camchain*.yaml in the folder, if any
    std::string groundtruth; // default: groundtruth.txt in the folder
};

ConvertReport convert_uzh_fpv(const UzhFpvOptions& options, ConvertContext& out);

} // namespace slamfuse::datasets
