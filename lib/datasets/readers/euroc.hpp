#pragma once
// EuRoC MAV, ASL layout: mav0/{cam0,cam1}/{data.csv,data/,sensor.yaml}, mav0/imu0/{data.csv,sensor.yaml},
// mav0/state_groundtruth_estimate0/data.csv. Body frame = the IMU frame (EuRoC's "B"); each sensor's
// T_BS is its T_body_sensor. A frame is one stereo pair (cam0 and cam1 stamps must be equal); IMU rows go
// in batches into the frames they precede (rows after the last frame are left out, with a warning).
// Ground truth (of the body) from state_groundtruth_estimate0/data.csv, or a TUM/EuRoC file given.
#include "datasets/common/convert.hpp"

namespace slamfuse::datasets {

struct EurocOptions {
    std::string path;        // mav0/ or its parent
    std::string groundtruth; // a TUM or EuRoC trajectory file instead of state_groundtruth_estimate0/data.csv
};

ConvertReport convert_euroc(const EurocOptions& options, ConvertContext& out);

} // namespace slamfuse::datasets
