#include "datasets/readers/euroc.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/stereo_frames.hpp"
#include "datasets/common/text.hpp"
#include "datasets/common/timed_files.hpp"
#include "datasets/common/yaml_file.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace slamfuse::datasets {
namespace {

stream::Pose T_BS(const YamlFile& y) {
    const auto m = y.numbers("T_BS.data");
    if (m.size() != 16)
        throw DatasetError(y.path() + ": T_BS.data has " + std::to_string(m.size()) +
                           " numbers, expected 16");
    return geometry::to_stream(from_rows_3x4(m.data()));
}

stream::SensorInfo camera_info(const std::string& dir, std::uint16_t id, const ImageShape& shape) {
    const YamlFile y(join(dir, "sensor.yaml"));
    stream::SensorInfo s;
    s.id = id;
    s.kind = stream::SensorKind::Camera;
    s.name = fs::path(dir).filename().string();
    s.rate_hz = y.number("rate_hz");
    s.T_body_sensor = T_BS(y);
    const auto res = y.numbers("resolution");
    if (res.size() != 2) throw DatasetError(y.path() + ": 'resolution' is not [width, height]");
    if (res[0] != shape.width || res[1] != shape.height)
        throw DatasetError(y.path() + ": resolution " + std::to_string(int(res[0])) + "x" +
                           std::to_string(int(res[1])) + " does not match the images (" +
                           std::to_string(shape.width) + "x" + std::to_string(shape.height) + ")");
    s.width = shape.width;
    s.height = shape.height;
    s.format = stream::PixelFormat::Mono8;
    s.camera_model = y.text("camera_model");
    const auto k = y.numbers("intrinsics");
    if (k.size() != 4) throw DatasetError(y.path() + ": 'intrinsics' is not [fu, fv, cu, cv]");
    s.intrinsics = {k[0], k[1], k[2], k[3]};
    const std::string model = y.text("distortion_model");
    s.distortion_model = model == "radial-tangential" ? "radtan" : model;
    s.distortion = y.numbers("distortion_coefficients");
    return s;
}

} // namespace

ConvertReport convert_euroc(const EurocOptions& o, ConvertContext& out) {
    ConvertReport report;
    const std::string mav0 = is_dir(join(o.path, "mav0")) ? join(o.path, "mav0") : o.path;
    require_dir(join(mav0, "cam0"), "EuRoC cam0 (give mav0/ or its parent)");
    const std::string cam0 = join(mav0, "cam0"), cam1 = join(mav0, "cam1"), imu0 = join(mav0, "imu0");
    const FileList left = read_file_list(join(cam0, "data.csv"), join(cam0, "data"), true);
    const bool stereo = is_dir(cam1);
    FileList right;
    if (stereo) {
        right = read_file_list(join(cam1, "data.csv"), join(cam1, "data"), true);
        require_same_stamps(left, "cam0", right, join(cam1, "data.csv"));
    }
    if (left.stamps.empty()) throw DatasetError(join(cam0, "data.csv") + ": no images listed");

    std::vector<stream::ImuSample> imu;
    std::vector<std::int64_t> imu_stamps;
    if (const std::string p = join(imu0, "data.csv"); is_file(p)) {
        imu = read_imu_file(p, {7, 0, 1, parse_int_ns, "7 columns (timestamp, w xyz, a xyz)"}, imu_stamps);
    } else {
        report.warnings.push_back(p + ": missing; no IMU");
    }

    geometry::Trajectory gt;
    const std::string gt_csv = join(join(mav0, "state_groundtruth_estimate0"), "data.csv");
    if (!o.groundtruth.empty())
        gt = read_ground_truth(o.groundtruth);
    else if (is_file(gt_csv))
        gt = read_ground_truth(gt_csv);
    else
        report.warnings.push_back(gt_csv + ": missing (and no --groundtruth); no ground truth");

    const ImageShape shape = probe_image(left.files[0], stream::PixelFormat::Mono8);

    stream::StreamInfo info;
    info.dataset = "euroc";
    const fs::path parent = fs::path(mav0).lexically_normal().parent_path();
    info.sequence = parent.filename().string();
    info.source = o.path;
    info.extra["body_frame"] = "imu0 (EuRoC B)";
    if (!gt.empty()) info.extra["groundtruth"] = o.groundtruth.empty() ? gt_csv : o.groundtruth;
    begin_stream(out.writer, info, out.provenance);

    enum : std::uint16_t { kCam0 = kStereoLeft, kCam1 = kStereoRight, kImu = kStereoImu, kGt = kStereoGt };
    out.writer.write(camera_info(cam0, kCam0, shape));
    if (stereo) {
        out.writer.write(camera_info(cam1, kCam1, shape));
        out.writer.write(stereo_pair_sensor(20));
    }
    if (!imu.empty()) {
        const YamlFile y(join(imu0, "sensor.yaml"));
        stream::SensorInfo s;
        s.id = kImu;
        s.kind = stream::SensorKind::Imu;
        s.name = "imu0";
        s.rate_hz = y.number("rate_hz");
        s.T_body_sensor = T_BS(y);
        s.gyro_noise = y.number("gyroscope_noise_density");
        s.gyro_random_walk = y.number("gyroscope_random_walk");
        s.accel_noise = y.number("accelerometer_noise_density");
        s.accel_random_walk = y.number("accelerometer_random_walk");
        out.writer.write(s);
    }
    if (!gt.empty()) out.writer.write(ground_truth_sensor(kGt, 200));
    write_stereo_frames(out.writer, {left, stereo ? &right : nullptr, shape, imu, imu_stamps, gt}, report);
    return report;
}

} // namespace slamfuse::datasets
