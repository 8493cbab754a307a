#pragma once
// One image's ORB features, with a depth per keypoint when the sensors give one (RGB-D depth image, or a
// match in the right image of a rectified stereo pair).
#include "algorithms/camera/orb/camera.hpp"
#include "algorithms/camera/orb/config.hpp"

#include <opencv2/features2d.hpp>
#include <vector>

namespace slamfuse::algorithms::orb {

struct Frame {
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;         // CV_8U, one 32-byte row a keypoint
    std::vector<double> depth;   // metres along the optical axis; 0 = unknown
    std::vector<double> u_right; // u in the (virtual) right image: u - bf / z; only where depth > 0
    std::size_t size() const { return keypoints.size(); }
};

/// ORB keypoints spread over the image: cv::ORB asked for 3x the features, then the strongest of each
/// cell of a grid kept (about features / cells per cell), so that texture-rich corners do not take them all.
class Extractor {
  public:
    explicit Extractor(const OrbConfig& config);
    Frame extract(const cv::Mat& gray) const;
    const std::vector<double>& level_sigma() const { return sigma_; } // scale_factor^level

  private:
    OrbConfig config_;
    cv::Ptr<cv::ORB> orb_;
    std::vector<double> sigma_;
};

/// Depth per keypoint from a registered depth image (metres = raw / scale for 16 bit, or 32-bit float
/// metres); `bf` = fx * the virtual baseline for u_right.
void depth_from_image(Frame& frame, const cv::Mat& depth, double scale, double max_depth, double bf);

/// Depth per keypoint from the right image of a rectified pair: the best ORB match on the same rows (within
/// 2 pixels scaled by the keypoint's level) at a positive disparity, refined to subpixel by a parabola
/// through the sum of absolute differences of 11x11 patches; z = fx baseline / disparity.
void depth_from_stereo(Frame& left, const Frame& right, const cv::Mat& left_image, const cv::Mat& right_image,
                       const StereoRig& rig, const OrbConfig& config, const std::vector<double>& sigma);

} // namespace slamfuse::algorithms::orb
