#include "datasets/readers/kitti/kitti.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/readers/kitti/calib.hpp"
#include "datasets/common/output.hpp"
#include "datasets/readers/kitti/oxts.hpp"
#include "datasets/common/text.hpp"
#include "datasets/readers/kitti/velodyne.hpp"
#include "geometry/trajectory_io.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

namespace fs = std::filesystem;

namespace slamfuse::datasets {
namespace {

using stream::PixelFormat;
using stream::RecordType;
using stream::SensorInfo;
using stream::SensorKind;

struct CameraSource {
    std::string dir;                // folder of the image files
    std::vector<std::string> files; // one per frame
    std::vector<std::int64_t> stamps;
    PixelFormat format;
    std::vector<double> P; // 3x4 rectified projection
    std::uint16_t id = 0;
    ImageShape shape;
};

struct KittiSequence {
    KittiLayout layout;
    std::string name;
    std::size_t frames = 0;
    std::vector<CameraSource> cameras;
    std::vector<std::string> scans;
    std::vector<std::int64_t> scan_stamps;
    std::vector<double> scan_period_s; // per scan, from timestamps_start/end
    std::vector<std::int64_t> gt_stamps;
    std::vector<Eigen::Isometry3d> gt;
    std::vector<OxtsPacket> oxts;                                  // raw layout: also an IMU at 10 Hz
    Eigen::Isometry3d T_cam0_velo = Eigen::Isometry3d::Identity(); // rectified cam0 <- velodyne
    Eigen::Isometry3d T_body_cam0 = Eigen::Isometry3d::Identity();
    bool have_velo_calib = false;
};

std::vector<std::int64_t> read_datetimes(const std::string& path) {
    std::vector<std::int64_t> out;
    for (const Line& l : read_lines(path)) {
        try {
            out.push_back(parse_datetime_ns(l.text));
        } catch (const std::invalid_argument& e) {
            throw DatasetError(at(path, l.number) + ": " + e.what());
        }
    }
    require_increasing(out, path);
    return out;
}

void require_count(std::size_t have, std::size_t want, const std::string& path, const std::string& what) {
    if (have != want)
        throw DatasetError(path + ": " + std::to_string(have) + " " + what + ", expected " +
                           std::to_string(want) + " (one per frame)");
}

/// Camera i in the rectified cam0 frame: P_i = K [I | t]  =>  X_i = X_0 + t with t = K^-1 P_i(:, 3).
Eigen::Isometry3d T_cami_cam0(const std::vector<double>& P) {
    const double tz = P[11];
    const double ty = (P[7] - P[6] * tz) / P[5];
    const double tx = (P[3] - P[1] * ty - P[2] * tz) / P[0];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(tx, ty, tz);
    return T;
}

KittiSequence scan_raw(const KittiOptions& o) {
    KittiSequence s;
    s.layout = KittiLayout::Raw;
    const fs::path drive = fs::path(o.path).lexically_normal();
    s.name = drive.filename().empty() ? drive.parent_path().filename().string() : drive.filename().string();
    const std::string parent =
        (drive.filename().empty() ? drive.parent_path() : drive).parent_path().string();
    const KittiCalib c2c = read_kitti_calib(join(parent, "calib_cam_to_cam.txt"));
    const KittiCalib v2c = read_kitti_calib(join(parent, "calib_velo_to_cam.txt"));
    const KittiCalib i2v = read_kitti_calib(join(parent, "calib_imu_to_velo.txt"));

    // Frames: the OXTS packets define the sequence (ground truth); every sensor must match their count.
    const std::string oxts_dir = join(o.path, "oxts");
    const bool have_oxts = is_dir(oxts_dir);
    if (have_oxts) {
        s.gt_stamps = read_datetimes(join(oxts_dir, "timestamps.txt"));
        for (std::size_t i = 0; i < s.gt_stamps.size(); ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "%010zu.txt", i);
            s.oxts.push_back(read_oxts(join(join(oxts_dir, "data"), name)));
        }
        s.gt = oxts_to_poses(s.oxts);
    }
    std::optional<std::size_t> frames;
    auto agree = [&](std::size_t n, const std::string& path) {
        if (!frames)
            frames = n;
        else
            require_count(n, *frames, path, "timestamps");
    };
    if (have_oxts) agree(s.gt_stamps.size(), join(oxts_dir, "timestamps.txt"));

    const Eigen::Isometry3d T_velo_imu = i2v.rigid();
    const Eigen::Isometry3d T_cam_velo = v2c.rigid();
    Eigen::Isometry3d R_rect = Eigen::Isometry3d::Identity();
    {
        const auto& r = c2c.get("R_rect_00", 9);
        Eigen::Matrix3d m;
        m << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
        R_rect.linear() = Eigen::Quaterniond(m).normalized().toRotationMatrix();
    }
    s.T_cam0_velo = R_rect * T_cam_velo;
    s.have_velo_calib = true;
    s.T_body_cam0 = (s.T_cam0_velo * T_velo_imu).inverse();

    if (o.images) {
        for (int i = 0; i < 4; ++i) {
            char dir[16], key[16];
            std::snprintf(dir, sizeof dir, "image_%02d", i);
            std::snprintf(key, sizeof key, "P_rect_%02d", i);
            const std::string cam_dir = join(o.path, dir);
            if (!is_dir(cam_dir)) continue;
            CameraSource cam;
            cam.dir = join(cam_dir, "data");
            cam.stamps = read_datetimes(join(cam_dir, "timestamps.txt"));
            agree(cam.stamps.size(), join(cam_dir, "timestamps.txt"));
            for (std::size_t k = 0; k < cam.stamps.size(); ++k) {
                char name[32];
                std::snprintf(name, sizeof name, "%010zu.png", k);
                cam.files.push_back(join(cam.dir, name));
                require_file(cam.files.back(), "image");
            }
            require_count(list_files(cam.dir, ".png").size(), cam.stamps.size(), cam.dir, "images");
            cam.format = i < 2 ? PixelFormat::Mono8 : PixelFormat::Rgb8;
            cam.P = c2c.get(key, 12);
            s.cameras.push_back(std::move(cam));
        }
    }
    const std::string velo_dir = join(o.path, "velodyne_points");
    if (o.lidar && is_dir(velo_dir)) {
        s.scan_stamps = read_datetimes(join(velo_dir, "timestamps.txt"));
        agree(s.scan_stamps.size(), join(velo_dir, "timestamps.txt"));
        std::vector<std::int64_t> start, end;
        if (is_file(join(velo_dir, "timestamps_start.txt")) &&
            is_file(join(velo_dir, "timestamps_end.txt"))) {
            start = read_datetimes(join(velo_dir, "timestamps_start.txt"));
            end = read_datetimes(join(velo_dir, "timestamps_end.txt"));
            require_count(start.size(), s.scan_stamps.size(), join(velo_dir, "timestamps_start.txt"),
                          "timestamps");
            require_count(end.size(), s.scan_stamps.size(), join(velo_dir, "timestamps_end.txt"),
                          "timestamps");
        }
        for (std::size_t k = 0; k < s.scan_stamps.size(); ++k) {
            char name[32];
            std::snprintf(name, sizeof name, "%010zu.bin", k);
            s.scans.push_back(join(join(velo_dir, "data"), name));
            require_file(s.scans.back(), "Velodyne scan");
            s.scan_period_s.push_back(start.empty() ? 0.1 : (end[k] - start[k]) * 1e-9);
        }
        require_count(list_files(join(velo_dir, "data"), ".bin").size(), s.scan_stamps.size(),
                      join(velo_dir, "data"), "scans");
    }
    if (!frames)
        throw DatasetError(o.path + ": no oxts/, image_0x/ or velodyne_points/ folder with timestamps.txt");
    s.frames = *frames;
    return s;
}

KittiSequence scan_odometry(const KittiOptions& o, ConvertReport& report) {
    KittiSequence s;
    s.layout = KittiLayout::Odometry;
    const fs::path seq = fs::path(o.path).lexically_normal();
    s.name = seq.filename().empty() ? seq.parent_path().filename().string() : seq.filename().string();
    const KittiCalib calib = read_kitti_calib(join(o.path, "calib.txt"));

    std::optional<std::size_t> frames;
    auto agree = [&](std::size_t n, const std::string& path, const std::string& what) {
        if (!frames)
            frames = n;
        else
            require_count(n, *frames, path, what);
    };
    if (o.images) {
        for (int i = 0; i < 4; ++i) {
            const std::string dir = join(o.path, "image_" + std::to_string(i));
            if (!is_dir(dir)) continue;
            CameraSource cam;
            cam.dir = dir;
            cam.files = list_files(dir, ".png");
            agree(cam.files.size(), dir, "images");
            cam.format = i < 2 ? PixelFormat::Mono8 : PixelFormat::Rgb8;
            cam.P = calib.get("P" + std::to_string(i), 12);
            s.cameras.push_back(std::move(cam));
        }
    }
    const std::string velo_dir = join(o.path, "velodyne");
    if (o.lidar && is_dir(velo_dir)) {
        s.scans = list_files(velo_dir, ".bin");
        agree(s.scans.size(), velo_dir, "scans");
        s.scan_period_s.assign(s.scans.size(), 0.1);
        if (calib.has("Tr")) {
            s.T_cam0_velo = from_rows_3x4(calib.get("Tr", 12).data());
            s.have_velo_calib = true;
        } else {
            report.warnings.push_back(join(o.path, "calib.txt") +
                                      ": no Tr (velodyne to cam0): LiDAR extrinsics left at identity");
        }
    }
    if (!frames) throw DatasetError(o.path + ": no image_0..3/ or velodyne/ folder");
    s.frames = *frames;

    std::vector<std::int64_t> stamps;
    const std::string times = join(o.path, "times.txt");
    if (is_file(times)) {
        for (const Line& l : read_lines(times)) {
            try {
                stamps.push_back(parse_seconds_ns(l.text));
            } catch (const std::invalid_argument& e) {
                throw DatasetError(at(times, l.number) + ": " + e.what());
            }
        }
        require_count(stamps.size(), s.frames, times, "timestamps");
        require_increasing(stamps, times);
    } else {
        report.warnings.push_back(times + ": missing; frames stamped at a nominal 10 Hz");
        for (std::size_t i = 0; i < s.frames; ++i)
            stamps.push_back(static_cast<std::int64_t>(i) * 100'000'000);
    }
    for (auto& cam : s.cameras)
        cam.stamps = stamps;
    s.scan_stamps = s.scans.empty() ? std::vector<std::int64_t>{} : stamps;

    const std::string poses =
        (seq.filename().empty() ? seq.parent_path() : seq).parent_path().parent_path().string() + "/poses/" +
        s.name + ".txt";
    if (is_file(poses)) {
        try {
            geometry::ReadOptions ro;
            ro.format = geometry::TrajectoryFormat::Kitti;
            s.gt = geometry::read_trajectory(poses, ro).poses;
        } catch (const geometry::TrajectoryError& e) {
            throw DatasetError(e.what());
        }
        require_count(s.gt.size(), s.frames, poses, "poses");
        s.gt_stamps = stamps;
    } else {
        report.warnings.push_back(poses + ": missing; no ground truth");
    }
    return s;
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
    KittiSequence s = layout == KittiLayout::Raw ? scan_raw(o) : scan_odometry(o, report);
    if (s.gt.empty() && layout == KittiLayout::Raw)
        report.warnings.push_back(o.path + ": no oxts/; no ground truth");

    stream::StreamInfo info;
    info.dataset = "kitti";
    info.sequence = s.name;
    info.source = o.path;
    info.extra["layout"] = layout == KittiLayout::Raw ? "raw" : "odometry";
    info.extra["body_frame"] =
        layout == KittiLayout::Raw ? "oxts (IMU/GPS)" : "cam0 (rectified left gray camera)";
    begin_stream(out.writer, info, out.provenance);

    std::uint16_t next_id = 0;
    const double rate = 10.0;
    for (std::size_t i = 0; i < s.cameras.size(); ++i) {
        CameraSource& cam = s.cameras[i];
        cam.shape = probe_image(cam.files.at(0), cam.format);
        const Projection p = projection(cam.P);
        SensorInfo si;
        si.id = cam.id = next_id++;
        si.kind = SensorKind::Camera;
        const std::string folder = fs::path(cam.dir).filename() == "data"
                                       ? fs::path(cam.dir).parent_path().filename().string()
                                       : fs::path(cam.dir).filename().string();
        si.name = folder;
        si.rate_hz = rate;
        si.T_body_sensor = geometry::to_stream(s.T_body_cam0 * T_cami_cam0(cam.P).inverse());
        si.width = cam.shape.width;
        si.height = cam.shape.height;
        si.format = cam.format;
        si.camera_model = "pinhole";
        si.intrinsics = {p.fx, p.fy, p.cx, p.cy};
        si.distortion_model = "none";
        si.extra["rectified"] = "true";
        out.writer.write(si);
    }
    // Stereo pairs: gray (0, 1) and colour (2, 3), when both members are there.
    auto pair = [&](const std::string& left, const std::string& right, const std::string& name) {
        const CameraSource *l = nullptr, *r = nullptr;
        for (const auto& c : s.cameras) {
            const std::string n = fs::path(c.dir).filename() == "data"
                                      ? fs::path(c.dir).parent_path().filename().string()
                                      : fs::path(c.dir).filename().string();
            if (n == left) l = &c;
            if (n == right) r = &c;
        }
        if (!l || !r) return;
        SensorInfo si;
        si.id = next_id++;
        si.kind = SensorKind::StereoPair;
        si.name = name;
        si.rate_hz = rate;
        si.members = {l->id, r->id};
        si.extra["baseline_m"] = std::to_string(projection(l->P).tx - projection(r->P).tx);
        out.writer.write(si);
    };
    if (layout == KittiLayout::Raw) {
        pair("image_00", "image_01", "stereo_gray");
        pair("image_02", "image_03", "stereo_color");
    } else {
        pair("image_0", "image_1", "stereo_gray");
        pair("image_2", "image_3", "stereo_color");
    }
    std::uint16_t lidar_id = stream::kNoSensor, gt_id = stream::kNoSensor, imu_id = stream::kNoSensor;
    if (!s.scans.empty()) {
        SensorInfo si;
        si.id = lidar_id = next_id++;
        si.kind = SensorKind::Lidar;
        si.name = "velodyne";
        si.rate_hz = rate;
        si.T_body_sensor = geometry::to_stream(s.T_body_cam0 * s.T_cam0_velo);
        si.beams = 64;
        si.fov_up_deg = 2.0;
        si.fov_down_deg = -24.9;
        si.min_range = 0.9;
        si.max_range = 120.0;
        si.extra["model"] = "Velodyne HDL-64E";
        si.extra["ring_order"] = "0 = uppermost laser (file order)";
        out.writer.write(si);
    }
    if (!s.oxts.empty()) {
        SensorInfo si;
        si.id = imu_id = next_id++;
        si.kind = SensorKind::Imu;
        si.name = "oxts";
        si.rate_hz = rate;
        si.extra["note"] =
            "OXTS RT3003 rates and accelerations, one sample per frame (the sync drives hold 10 Hz)";
        out.writer.write(si);
    }
    if (!s.gt.empty()) {
        SensorInfo si;
        si.id = gt_id = next_id++;
        si.kind = SensorKind::GroundTruth;
        si.name = layout == KittiLayout::Raw ? "oxts" : "poses";
        si.rate_hz = rate;
        si.reference = "body";
        si.extra["source"] = layout == KittiLayout::Raw
                                 ? "oxts, converted as convertOxtsToPose.m, relative to frame 0"
                                 : "poses/" + s.name + ".txt (cam0 in the first cam0 frame)";
        out.writer.write(si);
    }

    for (std::size_t f = 0; f < s.frames; ++f) {
        if (imu_id != stream::kNoSensor) {
            const OxtsPacket& p = s.oxts[f];
            const stream::ImuSample sample{s.gt_stamps[f], {p.wx, p.wy, p.wz}, {p.ax, p.ay, p.az}};
            out.writer.write(stream::RecordMeta{imu_id, f, s.gt_stamps[f]}, stream::ImuBatch{{&sample, 1}});
        }
        if (gt_id != stream::kNoSensor)
            write_pose(out.writer, gt_id, f, s.gt_stamps[f], geometry::to_stream(s.gt[f]));
        for (const auto& cam : s.cameras)
            write_image_file(out.writer, RecordType::Image, {cam.id, f, cam.stamps[f]}, cam.files[f],
                             cam.shape);
        if (lidar_id != stream::kNoSensor) {
            const auto points = read_velodyne_bin(s.scans[f], s.scan_period_s[f]);
            out.writer.write(stream::RecordMeta{lidar_id, f, s.scan_stamps[f]}, stream::PointCloud{points});
        }
        ++report.frames;
    }
    return report;
}

} // namespace slamfuse::datasets
