#pragma once
// Undoing a camera's lens distortion, for orb and the RGB-D front end: OpenCV's remap tables give each
// pixel of the undistorted pinhole image the raw image's value where the distortion puts it. Models (the
// sensor description's distortion_model): "radtan" (k1 k2 p1 p2 [k3], OpenCV's plumb bob), "equidistant"
// (k1 k2 k3 k4, OpenCV's fisheye), "none" or "".
#include "stream/records.hpp"

#include <opencv2/core.hpp>

namespace slamfuse::algorithms::camera {

/// Throws std::invalid_argument naming the camera when its distortion is unusable: an unknown model,
/// coefficients that are not finite, or, when any is non-zero, the wrong number of them.
void check_distortion(const stream::SensorInfo& camera);

/// A radtan or equidistant model with a non-zero coefficient.
bool distorted(const stream::SensorInfo& camera);

/// The coefficients as OpenCV takes them: radtan k1 k2 p1 p2 k3 (k3 = 0 when not given; five zeros for
/// none), equidistant k1 k2 k3 k4.
cv::Mat distortion_coefficients(const stream::SensorInfo& camera);

/// The camera matrix K = [fx 0 cx; 0 fy cy; 0 0 1] (CV_64F) of the sensor description's intrinsics.
cv::Mat camera_matrix(const stream::SensorInfo& camera);

/// Remap tables; none when there is nothing to undo.
struct Undistortion {
    cv::Mat map1, map2;
    /// The image undistorted (the image itself without tables); 0 where the raw image has no pixel.
    cv::Mat apply(const cv::Mat& image, int interpolation) const;
};

/// The tables that take the raw image of `camera` to the pinhole camera `P` (3x3 or 3x4, default K: the
/// same intrinsics without distortion) after the rotation `R` (rectification; default none), of OpenCV's
/// `map_type`: CV_16SC2 (fixed point, orb's) or CV_32FC1 (the RGB-D front end's), which round differently.
/// No tables when the camera is not distorted and nothing is rotated. Checks the camera (check_distortion).
Undistortion make_undistortion(const stream::SensorInfo& camera, int map_type, const cv::Mat& R = {},
                               const cv::Mat& P = {});

} // namespace slamfuse::algorithms::camera
