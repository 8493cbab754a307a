#pragma once
// The frame loop of the stereo + IMU + ground-truth layouts (EuRoC, UZH-FPV).
#include "datasets/common/convert.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/timed_files.hpp"
#include "geometry/trajectory.hpp"

#include <functional>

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
    const ImuSamples& imu; // sorted
    const geometry::Trajectory& gt;
};

/// How a reader describes the sensors of a stereo sequence.
struct StereoSensors {
    std::function<stream::SensorInfo(std::uint16_t id)> camera; // kStereoLeft or kStereoRight
    std::function<stream::SensorInfo()> imu;                    // called only when there are IMU samples
    double pair_rate_hz = 0, gt_rate_hz = 0;
};

/// Describes the sensors in id order (the left camera; the right one and the pair when stereo; the IMU
/// and the ground truth when they have data), then writes the frames (write_stereo_frames).
void write_stereo_sequence(ConvertContext& out, const StereoFrames& frames, const StereoSensors& sensors,
                           ConvertReport& report);

/// One frame per left image: the IMU samples and ground-truth poses up to its stamp (batch_bounds), the
/// left and right images; poses after the last image go to the last frame, IMU samples after it are
/// left out (a warning).
void write_stereo_frames(ConvertContext& out, const StereoFrames& frames, ConvertReport& report);

} // namespace slamfuse::datasets
