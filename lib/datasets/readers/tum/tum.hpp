#pragma once
// TUM RGB-D folders: rgb.txt, depth.txt (`stamp path` per line), groundtruth.txt (TUM trajectory of the
// colour camera's optical centre), accelerometer.txt (`stamp ax ay az`, optional).
// RGB and depth are associated as the benchmark's associate.py does (common/frame_timing.hpp); each frame is
// one pair, stamped with the RGB time. Body frame = the colour camera; depth is registered to it.
#include "datasets/common/convert.hpp"

#include <array>
#include <optional>

namespace slamfuse::datasets {

struct TumCamera {
    std::array<double, 4> intrinsics{}; // fx, fy, cx, cy
    std::vector<double> distortion;     // d0..d4 (radtan k1 k2 p1 p2 k3), empty when none
    std::string name;                   // "fr1", "fr2", "fr3", or the --camera file
};

/// The published calibration of fr1/fr2/fr3, from "freiburgN" in the folder name; nullopt otherwise.
std::optional<TumCamera> tum_camera_from_name(const std::string& folder);
/// A camera file: one line `fx fy cx cy [d0 d1 d2 d3 d4]`.
TumCamera read_tum_camera(const std::string& path);

struct TumOptions {
    std::string path;
    std::string camera_file;        // overrides the folder name
    double max_difference_s = 0.02; // associate.py --max_difference
    double offset_s = 0;            // associate.py --offset (added to depth stamps)
    double depth_scale = 5000;      // raw depth units per metre
};

ConvertReport convert_tum(const TumOptions& options, ConvertContext& out);

} // namespace slamfuse::datasets
