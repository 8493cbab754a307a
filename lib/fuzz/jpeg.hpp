#pragma once
// JPEG round trip through libjpeg (not OpenCV's imgcodecs: its dependencies cost a tool ~0.5 s to load).
#include <opencv2/core.hpp>

namespace slamfuse::fuzz {

/// Encodes an 8-bit mono or 3-channel image as JPEG at `quality` (1..100) and decodes it into `dst`.
/// `rgb`: channels are R, G, B (else B, G, R).
void jpeg_round_trip(const cv::Mat& src, cv::Mat& dst, int quality, bool rgb);

} // namespace slamfuse::fuzz
