#pragma once
// Frames from independently timed sensors (ROS bags, extracted LiDAR/camera folders): frame times, which
// message of each data sensor joins each frame, optional resampling to one rate (--sync-hz), and the
// frame loop with IMU batches and ground truth. Rules: docs/datasets.md, "ROS 1 bags".
#include "datasets/common/convert.hpp"
#include "geometry/trajectory.hpp"

#include <functional>

namespace slamfuse::datasets {

/// Sensor ids of a timed sequence.
enum TimedIds : std::uint16_t { kTimedLidar = 0, kTimedCamera = 1, kTimedImu = 2, kTimedGt = 3 };

/// The LiDAR's description: beams = the largest ring of its first scan + 1.
stream::SensorInfo lidar_sensor(const std::string& name, double rate_hz,
                                const std::vector<stream::Point>& first_scan);

/// Frame times, and for each data sensor the (sorted) message of each frame, or -1.
struct FramePlan {
    std::vector<std::int64_t> ticks;
    std::vector<std::vector<long>> pick;
    double rate_hz = 0;
};

/// `stamps[i]`: sorted stamps of data sensor i; the first sets the frames unless `sync_hz` > 0 (then
/// frames every 1 / sync_hz s over the span all cover, each sensor's nearest message within half a
/// period). Throws DatasetError (naming `source`) when no frame results.
FramePlan plan_frames(const std::vector<std::vector<std::int64_t>>& stamps, double sync_hz,
                      const std::string& source, ConvertReport& report);

/// Messages per second of sorted stamps (0 for fewer than two).
double rate_of(const std::vector<std::int64_t>& stamps);

struct TimedFrames {
    /// Writes message n (sorted position) of data sensor i as a record of `frame`.
    std::function<void(std::size_t i, std::uint64_t frame, std::size_t n)> write_data;
    std::uint16_t imu_sensor = 0, gt_sensor = 0;
    const std::vector<stream::ImuSample>& imu; // sorted
    const geometry::Trajectory& gt;
    bool interpolate_gt = false; // one pose per frame at its time (with --sync-hz), else batches
};

/// The frame loop; IMU samples after the last frame are left out (a warning).
void write_timed_frames(stream::Writer& writer, const FramePlan& plan, const TimedFrames& frames,
                        ConvertReport& report);

} // namespace slamfuse::datasets
