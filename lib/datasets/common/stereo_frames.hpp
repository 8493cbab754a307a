#pragma once
// The frame loop of the stereo + IMU + ground-truth layouts (EuRoC, UZH-FPV), and the sensor descriptions
// and warnings every timed reader shares.
#include "datasets/common/convert.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/timed_files.hpp"
#include "geometry/trajectory.hpp"

namespace slamfuse::datasets {

/// Sensor ids of a stereo sequence.
enum StereoIds : std::uint16_t {
    kStereoLeft = 0,
    kStereoRight = 1,
    kStereoPair = 2,
    kStereoImu = 3,
    kStereoGt = 4
};

struct StereoFrames {
    const FileList& left;
    const FileList* right; // null: mono
    ImageShape shape;
    const std::vector<stream::ImuSample>& imu; // sorted, with `imu_stamps` their stamps
    const std::vector<std::int64_t>& imu_stamps;
    const geometry::Trajectory& gt;
};

/// One frame per left image: the IMU samples and ground-truth poses up to its stamp (batch_bounds), the
/// left and right images; poses after the last image go to the last frame, IMU samples after it are
/// left out (a warning).
void write_stereo_frames(stream::Writer& writer, const StereoFrames& frames, ConvertReport& report);

/// The stereo pair of kStereoLeft and kStereoRight.
stream::SensorInfo stereo_pair_sensor(double rate_hz);

/// The ground-truth sensor: poses of the body.
stream::SensorInfo ground_truth_sensor(std::uint16_t id, double rate_hz);

/// Warns when samples [bounds[n], bounds[n+1]) come after the last frame (see batch_bounds).
void warn_imu_after_last_frame(const std::vector<std::size_t>& imu_bounds, ConvertReport& report);

} // namespace slamfuse::datasets
