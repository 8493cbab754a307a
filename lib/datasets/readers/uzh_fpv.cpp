#include "datasets/readers/uzh_fpv.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/stereo_frames.hpp"
#include "datasets/common/text.hpp"
#include "datasets/common/timed_files.hpp"
#include "datasets/common/yaml_file.hpp"
#include "geometry/trajectory_io.hpp"

#include <filesystem>
#include <optional>
#include <sstream>

namespace fs = std::filesystem;

namespace slamfuse::datasets {
namespace {

/// `id timestamp path` lines: stamps in seconds, paths relative to the folder.
FileList read_image_list(const std::string& path, const std::string& base) {
    FileList list;
    for (const Line& l : read_lines(path)) {
        const auto f = split_fields(l.text);
        if (f.size() != 3) throw DatasetError(at(path, l.number) + ": expected 'id timestamp image'");
        try {
            list.stamps.push_back(parse_seconds_ns(f[1]));
        } catch (const std::invalid_argument& e) {
            throw DatasetError(at(path, l.number) + ": " + e.what());
        }
        list.files.push_back(join(base, f[2]));
        require_file(list.files.back(), "image (listed in " + at(path, l.number) + ")");
    }
    require_increasing(list.stamps, path);
    return list;
}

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

stream::SensorInfo camera(const YamlFile* calib, const std::string& cam, std::uint16_t id,
                          const ImageShape& shape) {
    stream::SensorInfo s;
    s.id = id;
    s.kind = stream::SensorKind::Camera;
    s.name = cam;
    s.width = shape.width;
    s.height = shape.height;
    s.format = stream::PixelFormat::Mono8;
    s.camera_model = "pinhole";
    if (!calib) return s;
    const auto k = calib->numbers(cam + ".intrinsics");
    if (k.size() != 4)
        throw DatasetError(calib->path() + ": '" + cam + ".intrinsics' is not [fu, fv, cu, cv]");
    s.intrinsics = {k[0], k[1], k[2], k[3]};
    s.distortion_model = calib->text(cam + ".distortion_model");
    s.distortion = calib->numbers(cam + ".distortion_coeffs");
    const auto res = calib->numbers(cam + ".resolution");
    if (res.size() != 2 || res[0] != shape.width || res[1] != shape.height)
        throw DatasetError(calib->path() + ": '" + cam + ".resolution' does not match the images (" +
                           std::to_string(shape.width) + "x" + std::to_string(shape.height) + ")");
    const auto T = calib->numbers(cam + ".T_cam_imu");
    if (T.size() != 16) throw DatasetError(calib->path() + ": '" + cam + ".T_cam_imu' is not a 4x4 matrix");
    s.T_body_sensor = geometry::to_stream(from_rows_3x4(T.data()).inverse());
    return s;
}

} // namespace

ConvertReport convert_uzh_fpv(const UzhFpvOptions& o, ConvertContext& out) {
    ConvertReport report;
    require_dir(o.path, "UZH-FPV");
    const FileList left = read_image_list(join(o.path, "left_images.txt"), o.path);
    if (left.stamps.empty()) throw DatasetError(join(o.path, "left_images.txt") + ": no images listed");
    const bool stereo = is_file(join(o.path, "right_images.txt"));
    FileList right;
    if (stereo) {
        right = read_image_list(join(o.path, "right_images.txt"), o.path);
        require_same_stamps(left, "left_images.txt", right, join(o.path, "right_images.txt"));
    }
    std::vector<stream::ImuSample> imu;
    std::vector<std::int64_t> imu_stamps;
    if (const std::string p = join(o.path, "imu.txt"); is_file(p)) {
        imu = read_imu_file(p, {8, 1, 2, parse_seconds_ns, "'id timestamp wx wy wz ax ay az'"}, imu_stamps);
    } else {
        report.warnings.push_back(p + ": missing; no IMU");
    }
    geometry::Trajectory gt;
    const std::string gt_path = o.groundtruth.empty() ? join(o.path, "groundtruth.txt") : o.groundtruth;
    if (is_file(gt_path))
        gt = read_uzh_groundtruth(gt_path);
    else if (!o.groundtruth.empty())
        require_file(gt_path, "ground-truth file");
    else
        report.warnings.push_back(gt_path + ": missing; no ground truth");

    std::string calib_path = o.calibration;
    if (calib_path.empty())
        for (const auto& e : fs::directory_iterator(o.path))
            if (e.path().extension() == ".yaml" &&
                e.path().filename().string().find("camchain") != std::string::npos)
                calib_path = e.path().string();
    std::optional<YamlFile> calib;
    if (!calib_path.empty())
        calib.emplace(calib_path);
    else
        report.warnings.push_back(o.path +
                                  ": no camchain yaml (and no --calibration); camera intrinsics unknown");

    const ImageShape shape = probe_image(left.files[0], stream::PixelFormat::Mono8);
    stream::StreamInfo info;
    info.dataset = "uzh-fpv";
    info.sequence = fs::path(o.path).lexically_normal().filename().string();
    info.source = o.path;
    info.extra["body_frame"] = "imu";
    begin_stream(out.writer, info, out.provenance);
    enum : std::uint16_t { kLeft = kStereoLeft, kRight = kStereoRight, kImu = kStereoImu, kGt = kStereoGt };
    out.writer.write(camera(calib ? &*calib : nullptr, "cam0", kLeft, shape));
    if (stereo) {
        out.writer.write(camera(calib ? &*calib : nullptr, "cam1", kRight, shape));
        out.writer.write(stereo_pair_sensor(0));
    }
    if (!imu.empty()) {
        stream::SensorInfo s;
        s.id = kImu;
        s.kind = stream::SensorKind::Imu;
        s.name = "imu";
        out.writer.write(s);
    }
    if (!gt.empty()) out.writer.write(ground_truth_sensor(kGt, 0));
    write_stereo_frames(out.writer, {left, stereo ? &right : nullptr, shape, imu, imu_stamps, gt}, report);
    return report;
}

} // namespace slamfuse::datasets
