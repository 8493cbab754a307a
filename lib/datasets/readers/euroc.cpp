#include "datasets/readers/euroc.hpp"

#include "datasets/common/calibration_yaml.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/stereo_frames.hpp"
#include "datasets/common/timed_files.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace slamfuse::datasets {
namespace {

/// The folders of a sequence, and what was read from them.
struct EurocPlan {
    std::string mav0, cam0, cam1, imu0;
    FileList left, right;
    bool stereo = false;
    ImuSamples imu;
    geometry::Trajectory gt;
    std::string gt_file; // where `gt` came from
};

EurocPlan plan(const EurocOptions& o, ConvertReport& report) {
    EurocPlan p;
    p.mav0 = is_dir(join(o.path, "mav0")) ? join(o.path, "mav0") : o.path;
    require_dir(join(p.mav0, "cam0"), "EuRoC cam0 (give mav0/ or its parent)");
    p.cam0 = join(p.mav0, "cam0"), p.cam1 = join(p.mav0, "cam1"), p.imu0 = join(p.mav0, "imu0");
    p.left = read_file_list(join(p.cam0, "data.csv"), join(p.cam0, "data"), kNanosecondsFileIndex);
    p.stereo = is_dir(p.cam1);
    if (p.stereo) {
        p.right = read_file_list(join(p.cam1, "data.csv"), join(p.cam1, "data"), kNanosecondsFileIndex);
        require_same_stamps(p.left, "cam0", p.right, join(p.cam1, "data.csv"));
    }
    if (p.left.stamps.empty()) throw DatasetError(join(p.cam0, "data.csv") + ": no images listed");

    if (const std::string imu = join(p.imu0, "data.csv"); is_file(imu))
        p.imu = read_imu_file(imu, kEurocImuColumns);
    else
        report.warnings.push_back(imu + ": missing; no IMU");

    const std::string gt_csv = join(join(p.mav0, "state_groundtruth_estimate0"), "data.csv");
    p.gt_file = o.groundtruth.empty() ? gt_csv : o.groundtruth;
    if (!o.groundtruth.empty() || is_file(gt_csv))
        p.gt = read_ground_truth(p.gt_file);
    else
        report.warnings.push_back(gt_csv + ": missing (and no --groundtruth); no ground truth");
    return p;
}

stream::StreamInfo stream_info(const EurocOptions& o, const EurocPlan& p) {
    stream::StreamInfo info;
    info.dataset = "euroc";
    info.sequence = fs::path(p.mav0).lexically_normal().parent_path().filename().string();
    info.source = o.path;
    info.extra["body_frame"] = "imu0 (EuRoC B)";
    if (!p.gt.empty()) info.extra["groundtruth"] = p.gt_file;
    return info;
}

} // namespace

ConvertReport convert_euroc(const EurocOptions& o, ConvertContext& out) {
    ConvertReport report;
    const EurocPlan p = plan(o, report);
    const ImageShape shape = probe_image(p.left.files[0], stream::PixelFormat::Mono8);

    begin_stream(out.writer, stream_info(o, p), out.provenance);
    const StereoSensors sensors{
        [&](std::uint16_t id) {
            const std::string& dir = id == kStereoLeft ? p.cam0 : p.cam1;
            return euroc_camera_sensor(join(dir, "sensor.yaml"), id, fs::path(dir).filename().string(),
                                       shape);
        },
        [&] { return euroc_imu_sensor(join(p.imu0, "sensor.yaml"), kStereoImu, "imu0"); }, 20, 200};
    write_stereo_sequence(out, {p.left, p.stereo ? &p.right : nullptr, shape, p.imu, p.gt}, sensors, report);
    return report;
}

} // namespace slamfuse::datasets
