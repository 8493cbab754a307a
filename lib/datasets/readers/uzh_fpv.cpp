#include "datasets/readers/uzh_fpv.hpp"

#include "datasets/common/calibration_yaml.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/sensors.hpp"
#include "datasets/common/stereo_frames.hpp"
#include "datasets/common/timed_files.hpp"
#include "datasets/common/yaml_file.hpp"
#include "geometry/trajectory_io.hpp"

#include <filesystem>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;

namespace slamfuse::datasets {
namespace {

/// left_images.txt / right_images.txt: `id timestamp path`, stamps in seconds, paths relative to the folder.
constexpr IndexColumns kImageIndex{3, 1, 2, parse_seconds_ns, "'id timestamp image'"};

struct UzhPlan {
    FileList left, right;
    bool stereo = false;
    ImuSamples imu;
    geometry::Trajectory gt;
    std::optional<YamlFile> calibration;
};

/// groundtruth.txt with or without the leading id column, through lib/geometry's TUM parser.
geometry::Trajectory read_uzh_groundtruth(const std::string& path) {
    std::ostringstream tum;
    for (const Line& l : read_lines(path)) {
        const auto f = split_fields(l.text);
        if (f.size() != 8 && f.size() != 9)
            throw DatasetError(at(path, l.number) + ": expected '[id] timestamp tx ty tz qx qy qz qw'");
        for (std::size_t i = f.size() - 8; i < f.size(); ++i)
            tum << f[i] << (i + 1 < f.size() ? ' ' : '\n');
    }
    try {
        geometry::ReadOptions ro;
        ro.format = geometry::TrajectoryFormat::Tum;
        return geometry::parse_trajectory(tum.str(), path, ro);
    } catch (const geometry::TrajectoryError& e) {
        throw DatasetError(e.what());
    }
}

/// The --calibration file, else the one *camchain*.yaml in the folder; empty when there is none.
std::string find_calibration(const UzhFpvOptions& o) {
    std::string path = o.calibration;
    if (path.empty())
        for (const auto& e : fs::directory_iterator(o.path))
            if (e.path().extension() == ".yaml" &&
                e.path().filename().string().find("camchain") != std::string::npos)
                path = e.path().string();
    return path;
}

/// Camera `cam` (cam0, cam1) of the Kalibr camchain; without one, only the images' shape.
stream::SensorInfo camera_info(const YamlFile* calib, const std::string& cam, std::uint16_t id,
                               const ImageShape& shape) {
    if (!calib) return camera_sensor({.id = id, .name = cam, .shape = shape});
    return kalibr_camera_sensor(*calib, cam, id, shape);
}

UzhPlan plan(const UzhFpvOptions& o, ConvertReport& report) {
    UzhPlan p;
    require_dir(o.path, "UZH-FPV");
    p.left = read_file_list(join(o.path, "left_images.txt"), o.path, kImageIndex);
    if (p.left.stamps.empty()) throw DatasetError(join(o.path, "left_images.txt") + ": no images listed");
    p.stereo = is_file(join(o.path, "right_images.txt"));
    if (p.stereo) {
        p.right = read_file_list(join(o.path, "right_images.txt"), o.path, kImageIndex);
        require_same_stamps(p.left, "left_images.txt", p.right, join(o.path, "right_images.txt"));
    }
    if (const std::string imu = join(o.path, "imu.txt"); is_file(imu))
        p.imu = read_imu_file(imu, kUzhFpvImuColumns);
    else
        report.warnings.push_back(imu + ": missing; no IMU");

    const std::string gt = o.groundtruth.empty() ? join(o.path, "groundtruth.txt") : o.groundtruth;
    if (is_file(gt))
        p.gt = read_uzh_groundtruth(gt);
    else if (!o.groundtruth.empty())
        require_file(gt, "ground-truth file");
    else
        report.warnings.push_back(gt + ": missing; no ground truth");

    if (const std::string calib = find_calibration(o); !calib.empty())
        p.calibration.emplace(calib);
    else
        report.warnings.push_back(o.path +
                                  ": no camchain yaml (and no --calibration); camera intrinsics unknown");
    return p;
}

} // namespace

ConvertReport convert_uzh_fpv(const UzhFpvOptions& o, ConvertContext& out) {
    ConvertReport report;
    const UzhPlan p = plan(o, report);
    const ImageShape shape = probe_image(p.left.files[0], stream::PixelFormat::Mono8);

    stream::StreamInfo info;
    info.dataset = "uzh-fpv";
    info.sequence = fs::path(o.path).lexically_normal().filename().string();
    info.source = o.path;
    info.extra["body_frame"] = "imu";
    begin_stream(out.writer, info, out.provenance);

    const YamlFile* calib = p.calibration ? &*p.calibration : nullptr;
    const StereoSensors sensors{
        [&](std::uint16_t id) { return camera_info(calib, id == kStereoLeft ? "cam0" : "cam1", id, shape); },
        [] { return imu_sensor({.id = kStereoImu, .name = "imu"}); }, 0, 0};
    write_stereo_sequence(out, {p.left, p.stereo ? &p.right : nullptr, shape, p.imu, p.gt}, sensors, report);
    return report;
}

} // namespace slamfuse::datasets
