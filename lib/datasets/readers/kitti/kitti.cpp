#include "datasets/readers/kitti/kitti.hpp"

#include "datasets/common/files.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/sensors.hpp"
#include "datasets/readers/kitti/calib.hpp"
#include "datasets/readers/kitti/sequence.hpp"
#include "datasets/readers/kitti/velodyne.hpp"
#include "geometry/se3.hpp"

namespace slamfuse::datasets {
namespace {

constexpr double kRateHz = 10;

/// Sensor ids in the order they are described: cameras, stereo pairs, LiDAR, IMU, ground truth.
struct KittiIds {
    std::vector<std::uint16_t> cameras; // per KittiSequence::cameras
    std::uint16_t lidar = stream::kNoSensor, imu = stream::kNoSensor, gt = stream::kNoSensor;
};

/// Camera i in the rectified cam0 frame: P_i = K [I | t]  =>  X_i = X_0 + t with t = K^-1 P_i(:, 3).
Eigen::Isometry3d T_cami_cam0(const std::vector<double>& P) {
    const double tz = P[11];
    const double ty = (P[7] - P[6] * tz) / P[5];
    const double tx = (P[3] - P[1] * ty - P[2] * tz) / P[0];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(tx, ty, tz);
    return T;
}

stream::StreamInfo stream_info(const KittiSequence& s, const std::string& path) {
    stream::StreamInfo info;
    info.dataset = "kitti";
    info.sequence = s.name;
    info.source = path;
    const bool raw = s.layout == KittiLayout::Raw;
    info.extra["layout"] = raw ? "raw" : "odometry";
    info.extra["body_frame"] = raw ? "oxts (IMU/GPS)" : "cam0 (rectified left gray camera)";
    return info;
}

stream::SensorInfo camera_info(const KittiSequence& s, const KittiCamera& cam, std::uint16_t id,
                               const ImageShape& shape) {
    const Projection p = projection(cam.P);
    stream::SensorInfo si =
        camera_sensor({.id = id,
                       .name = cam.name,
                       .shape = shape,
                       .rate_hz = kRateHz,
                       .T_body_sensor = geometry::to_stream(s.T_body_cam0 * T_cami_cam0(cam.P).inverse()),
                       .intrinsics = {p.fx, p.fy, p.cx, p.cy},
                       .distortion_model = "none"});
    si.extra["rectified"] = "true";
    return si;
}

stream::SensorInfo velodyne_info(const KittiSequence& s, std::uint16_t id) {
    stream::SensorInfo si = lidar_sensor({.id = id,
                                          .name = "velodyne",
                                          .rate_hz = kRateHz,
                                          .T_body_sensor = geometry::to_stream(s.T_body_cam0 * s.T_cam0_velo),
                                          .beams = 64,
                                          .fov_up_deg = 2.0,
                                          .fov_down_deg = -24.9,
                                          .min_range = 0.9,
                                          .max_range = 120.0});
    si.extra["model"] = "Velodyne HDL-64E";
    si.extra["ring_order"] = "0 = uppermost laser (file order)";
    return si;
}

stream::SensorInfo oxts_imu_info(std::uint16_t id) {
    stream::SensorInfo si = imu_sensor({.id = id, .name = "oxts", .rate_hz = kRateHz});
    si.extra["note"] =
        "OXTS RT3003 rates and accelerations, one sample per frame (the sync drives hold 10 Hz)";
    return si;
}

stream::SensorInfo ground_truth_info(const KittiSequence& s, std::uint16_t id) {
    const bool raw = s.layout == KittiLayout::Raw;
    return ground_truth_sensor({.id = id,
                                .name = raw ? "oxts" : "poses",
                                .rate_hz = kRateHz,
                                .source = raw ? "oxts, converted as convertOxtsToPose.m, relative to frame 0"
                                              : "poses/" + s.name + ".txt (cam0 in the first cam0 frame)"});
}

/// Cameras, the gray (0, 1) and colour (2, 3) stereo pairs whose members are both there, the LiDAR, the
/// OXTS IMU and the ground truth, numbered in that order.
KittiIds describe_sensors(stream::Writer& writer, const KittiSequence& s, std::vector<ImageShape>& shapes) {
    KittiIds ids;
    std::uint16_t next_id = 0;
    for (const KittiCamera& cam : s.cameras) {
        shapes.push_back(probe_image(cam.files.at(0), cam.format));
        ids.cameras.push_back(next_id++);
        writer.write(camera_info(s, cam, ids.cameras.back(), shapes.back()));
    }
    const auto pair = [&](int left, int right, const std::string& name) {
        std::size_t l = s.cameras.size(), r = s.cameras.size();
        for (std::size_t i = 0; i < s.cameras.size(); ++i) {
            if (s.cameras[i].index == left) l = i;
            if (s.cameras[i].index == right) r = i;
        }
        if (l == s.cameras.size() || r == s.cameras.size()) return;
        writer.write(stereo_pair_sensor(
            {.id = next_id++,
             .name = name,
             .rate_hz = kRateHz,
             .left = ids.cameras[l],
             .right = ids.cameras[r],
             .baseline_m = projection(s.cameras[l].P).tx - projection(s.cameras[r].P).tx}));
    };
    pair(0, 1, "stereo_gray");
    pair(2, 3, "stereo_color");
    if (!s.scans.empty()) writer.write(velodyne_info(s, ids.lidar = next_id++));
    if (!s.oxts.empty()) writer.write(oxts_imu_info(ids.imu = next_id++));
    if (!s.gt.empty()) writer.write(ground_truth_info(s, ids.gt = next_id++));
    return ids;
}

/// Frame f: the OXTS sample, the ground-truth pose, every camera's image, the scan.
void write_frame(ConvertContext& out, const KittiSequence& s, const KittiIds& ids,
                 const std::vector<ImageShape>& shapes, std::size_t f) {
    stream::Writer& writer = out.writer;
    if (ids.imu != stream::kNoSensor) {
        const OxtsPacket& p = s.oxts[f];
        const stream::ImuSample sample{s.gt_stamps[f], {p.wx, p.wy, p.wz}, {p.ax, p.ay, p.az}};
        writer.write(stream::RecordMeta{ids.imu, f, s.gt_stamps[f]}, stream::ImuBatch{{&sample, 1}});
    }
    if (ids.gt != stream::kNoSensor)
        write_pose(writer, ids.gt, f, s.gt_stamps[f], geometry::to_stream(s.gt[f]));
    for (std::size_t i = 0; i < s.cameras.size(); ++i) {
        const KittiCamera& cam = s.cameras[i];
        write_image_file(out, stream::RecordType::Image, {ids.cameras[i], f, cam.stamps[f]}, cam.files[f],
                         shapes[i]);
    }
    if (ids.lidar != stream::kNoSensor) {
        const auto points = read_velodyne_bin(s.scans[f], s.scan_period_s[f]);
        writer.write(stream::RecordMeta{ids.lidar, f, s.scan_stamps[f]}, stream::PointCloud{points});
    }
}

} // namespace

KittiLayout detect_kitti_layout(const std::string& path) {
    if (is_dir(join(path, "oxts")) || is_dir(join(path, "image_00")) || is_dir(join(path, "velodyne_points")))
        return KittiLayout::Raw;
    if (is_file(join(path, "calib.txt")) || is_dir(join(path, "image_0")) || is_dir(join(path, "velodyne")))
        return KittiLayout::Odometry;
    if (!is_dir(path)) throw DatasetError(path + ": no such folder");
    throw DatasetError(path +
                       ": not a KITTI folder (expected a raw drive DATE_drive_NNNN_sync/ with oxts/, "
                       "image_00/, velodyne_points/, or an odometry sequences/NN/ with calib.txt, image_0/)");
}

ConvertReport convert_kitti(const KittiOptions& o, ConvertContext& out) {
    ConvertReport report;
    const KittiLayout layout = detect_kitti_layout(o.path);
    const KittiSequence s =
        layout == KittiLayout::Raw ? plan_raw_drive(o) : plan_odometry_sequence(o, report);
    if (s.gt.empty() && layout == KittiLayout::Raw)
        report.warnings.push_back(o.path + ": no oxts/; no ground truth");

    begin_stream(out.writer, stream_info(s, o.path), out.provenance);
    std::vector<ImageShape> shapes;
    const KittiIds ids = describe_sensors(out.writer, s, shapes);
    for (std::size_t f = 0; f < s.frames; ++f) {
        write_frame(out, s, ids, shapes, f);
        frame_written(out, report, s.frames);
    }
    return report;
}

} // namespace slamfuse::datasets
