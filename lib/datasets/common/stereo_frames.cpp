#include "datasets/common/stereo_frames.hpp"

#include "datasets/common/frame_timing.hpp"

namespace slamfuse::datasets {

void write_stereo_frames(stream::Writer& writer, const StereoFrames& s, ConvertReport& report) {
    const auto& stamps = s.left.stamps;
    const auto imu_bounds = batch_bounds(s.imu_stamps, stamps);
    const auto gt_bounds = batch_bounds(s.gt.stamps_ns, stamps);
    const std::size_t n = stamps.size();
    for (std::size_t f = 0; f < n; ++f) {
        write_imu(writer, kStereoImu, f, stamps[f], s.imu, imu_bounds[f], imu_bounds[f + 1]);
        write_poses(writer, kStereoGt, f, s.gt, gt_bounds[f], gt_bounds[f + 1]);
        write_image_file(writer, stream::RecordType::Image, {kStereoLeft, f, stamps[f]}, s.left.files[f],
                         s.shape);
        if (s.right)
            write_image_file(writer, stream::RecordType::Image, {kStereoRight, f, s.right->stamps[f]},
                             s.right->files[f], s.shape);
        ++report.frames;
    }
    write_poses(writer, kStereoGt, n - 1, s.gt, gt_bounds[n], gt_bounds[n + 1]);
    warn_imu_after_last_frame(imu_bounds, report);
}

stream::SensorInfo stereo_pair_sensor(double rate_hz) {
    stream::SensorInfo s;
    s.id = kStereoPair;
    s.kind = stream::SensorKind::StereoPair;
    s.name = "stereo";
    s.rate_hz = rate_hz;
    s.members = {kStereoLeft, kStereoRight};
    return s;
}

stream::SensorInfo ground_truth_sensor(std::uint16_t id, double rate_hz) {
    stream::SensorInfo s;
    s.id = id;
    s.kind = stream::SensorKind::GroundTruth;
    s.name = "groundtruth";
    s.rate_hz = rate_hz;
    s.reference = "body";
    return s;
}

void warn_imu_after_last_frame(const std::vector<std::size_t>& b, ConvertReport& report) {
    const std::size_t n = b.size() - 2;
    if (b[n + 1] > b[n])
        report.warnings.push_back(std::to_string(b[n + 1] - b[n]) +
                                  " IMU samples after the last frame are left out");
}

} // namespace slamfuse::datasets
