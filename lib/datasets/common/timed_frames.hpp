#pragma once
// The frame loop of independently timed sensors (ROS bags, extracted LiDAR/camera folders): per frame of a
// FramePlan (frame_timing.hpp), the IMU batch, the ground truth, and each data sensor's message. Rules:
// docs/datasets.md, "ROS 1 bags".
#include "datasets/common/convert.hpp"
#include "datasets/common/frame_timing.hpp"
#include "geometry/trajectory.hpp"

#include <functional>

namespace slamfuse::datasets {

/// Sensor ids of a timed sequence.
enum TimedIds : std::uint16_t { kTimedLidar = 0, kTimedCamera = 1, kTimedImu = 2, kTimedGt = 3 };

struct TimedFrames {
    /// Writes message n (sorted position) of data sensor i as a record of `frame`.
    std::function<void(std::size_t i, std::uint64_t frame, std::size_t n)> write_data;
    const std::vector<stream::ImuSample>& imu; // sorted
    const geometry::Trajectory& gt;
    bool interpolate_gt = false; // one pose per frame at its time (with --sync-hz), else batches
};

/// The frame loop, IMU as kTimedImu and ground truth as kTimedGt; IMU samples after the last frame are
/// left out (a warning).
void write_timed_frames(ConvertContext& out, const FramePlan& plan, const TimedFrames& frames,
                        ConvertReport& report);

} // namespace slamfuse::datasets
