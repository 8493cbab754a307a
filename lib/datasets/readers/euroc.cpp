#include "datasets/readers/euroc.hpp"

#include "datasets/common/image_file.hpp"
#include "datasets/common/matrices.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/sensors.hpp"
#include "datasets/common/stereo_frames.hpp"
#include "datasets/common/timed_files.hpp"
#include "datasets/common/yaml_file.hpp"
#include "geometry/se3.hpp"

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

stream::Pose T_BS(const YamlFile& y) {
    const auto m = y.numbers("T_BS.data");
    if (m.size() != 16)
        throw DatasetError(y.path() + ": T_BS.data has " + std::to_string(m.size()) +
                           " numbers, expected 16");
    return geometry::to_stream(from_rows_3x4(m.data()));
}

/// camN/sensor.yaml, checked against the images.
stream::SensorInfo camera_info(const std::string& dir, std::uint16_t id, const ImageShape& shape) {
    const YamlFile y(join(dir, "sensor.yaml"));
    const double rate_hz = y.number("rate_hz");
    const stream::Pose T = T_BS(y);
    const auto res = y.numbers("resolution");
    if (res.size() != 2) throw DatasetError(y.path() + ": 'resolution' is not [width, height]");
    if (res[0] != shape.width || res[1] != shape.height)
        throw DatasetError(y.path() + ": resolution " + std::to_string(int(res[0])) + "x" +
                           std::to_string(int(res[1])) + " does not match the images (" +
                           std::to_string(shape.width) + "x" + std::to_string(shape.height) + ")");
    const std::string camera_model = y.text("camera_model");
    const auto k = y.numbers("intrinsics");
    if (k.size() != 4) throw DatasetError(y.path() + ": 'intrinsics' is not [fu, fv, cu, cv]");
    const std::string distortion_model = y.text("distortion_model");
    return camera_sensor(
        {.id = id,
         .name = fs::path(dir).filename().string(),
         .shape = shape,
         .rate_hz = rate_hz,
         .T_body_sensor = T,
         .model = camera_model,
         .intrinsics = {k[0], k[1], k[2], k[3]},
         .distortion_model = distortion_model == "radial-tangential" ? "radtan" : distortion_model,
         .distortion = y.numbers("distortion_coefficients")});
}

/// imu0/sensor.yaml.
stream::SensorInfo imu_info(const std::string& dir) {
    const YamlFile y(join(dir, "sensor.yaml"));
    const double rate_hz = y.number("rate_hz");
    const stream::Pose T = T_BS(y);
    return imu_sensor({.id = kStereoImu,
                       .name = "imu0",
                       .rate_hz = rate_hz,
                       .T_body_sensor = T,
                       .noise = {.gyro_noise = y.number("gyroscope_noise_density"),
                                 .gyro_random_walk = y.number("gyroscope_random_walk"),
                                 .accel_noise = y.number("accelerometer_noise_density"),
                                 .accel_random_walk = y.number("accelerometer_random_walk")}});
}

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
        p.imu = read_imu_file(imu, {7, 0, 1, parse_int_ns, "7 columns (timestamp, w xyz, a xyz)"});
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
        [&](std::uint16_t id) { return camera_info(id == kStereoLeft ? p.cam0 : p.cam1, id, shape); },
        [&] { return imu_info(p.imu0); }, 20, 200};
    write_stereo_sequence(out.writer, {p.left, p.stereo ? &p.right : nullptr, shape, p.imu, p.gt}, sensors,
                          report);
    return report;
}

} // namespace slamfuse::datasets
