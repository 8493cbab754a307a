#include "datasets/common/stereo_frames.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/sensors.hpp"

namespace slamfuse::datasets {

void write_stereo_frames(ConvertContext& out, const StereoFrames& s, ConvertReport& report) {
    stream::Writer& writer = out.writer;
    const auto& stamps = s.left.stamps;
    const auto imu_bounds = batch_bounds(s.imu.stamps, stamps);
    const auto gt_bounds = batch_bounds(s.gt.stamps_ns, stamps);
    const std::size_t n = stamps.size();
    for (std::size_t f = 0; f < n; ++f) {
        write_imu(writer, kStereoImu, f, stamps[f], s.imu.samples, imu_bounds[f], imu_bounds[f + 1]);
        write_poses(writer, kStereoGt, f, s.gt, gt_bounds[f], gt_bounds[f + 1]);
        write_image_file(out, stream::RecordType::Image, {kStereoLeft, f, stamps[f]}, s.left.files[f],
                         s.shape);
        if (s.right)
            write_image_file(out, stream::RecordType::Image, {kStereoRight, f, s.right->stamps[f]},
                             s.right->files[f], s.shape);
        frame_written(out, report, n);
    }
    write_poses(writer, kStereoGt, n - 1, s.gt, gt_bounds[n], gt_bounds[n + 1]);
    warn_after_last_frame(imu_bounds, "IMU samples", report);
}

void write_stereo_sequence(ConvertContext& out, const StereoFrames& frames, const StereoSensors& sensors,
                           ConvertReport& report) {
    stream::Writer& writer = out.writer;
    writer.write(sensors.camera(kStereoLeft));
    if (frames.right) {
        writer.write(sensors.camera(kStereoRight));
        writer.write(stereo_pair_sensor({.id = kStereoPair,
                                         .rate_hz = sensors.pair_rate_hz,
                                         .left = kStereoLeft,
                                         .right = kStereoRight}));
    }
    if (!frames.imu.empty()) writer.write(sensors.imu());
    if (!frames.gt.empty())
        writer.write(ground_truth_sensor({.id = kStereoGt, .rate_hz = sensors.gt_rate_hz}));
    write_stereo_frames(out, frames, report);
}

} // namespace slamfuse::datasets
