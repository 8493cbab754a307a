// KITTI raw drives: DATE/DATE_drive_NNNN_sync/ beside the calibration files of DATE/.
#include "datasets/common/files.hpp"
#include "datasets/common/matrices.hpp"
#include "datasets/common/stamps.hpp"
#include "datasets/readers/kitti/calib.hpp"
#include "datasets/readers/kitti/sequence.hpp"

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace slamfuse::datasets {
namespace {

struct RawCalibration {
    KittiCalib cam_to_cam, velo_to_cam, imu_to_velo;
};

RawCalibration read_raw_calibration(const std::string& drive) {
    const fs::path p = fs::path(drive).lexically_normal();
    const std::string dir = (p.filename().empty() ? p.parent_path() : p).parent_path().string();
    return {read_kitti_calib(join(dir, "calib_cam_to_cam.txt")),
            read_kitti_calib(join(dir, "calib_velo_to_cam.txt")),
            read_kitti_calib(join(dir, "calib_imu_to_velo.txt"))};
}

std::vector<std::int64_t> read_datetimes(const std::string& path) {
    std::vector<std::int64_t> stamps = read_stamp_lines(path, parse_datetime_ns);
    require_increasing(stamps, path);
    return stamps;
}

/// The 10-digit file name of frame `k`: 0000000012.png.
std::string frame_file(std::size_t k, const char* ext) {
    char name[32];
    std::snprintf(name, sizeof name, "%010zu%s", k, ext);
    return name;
}

/// The OXTS packets are the ground truth (and a 10 Hz IMU).
void read_oxts_folder(const std::string& dir, KittiSequence& s, FrameCount& frames) {
    if (!is_dir(dir)) return;
    s.gt_stamps = read_datetimes(join(dir, "timestamps.txt"));
    for (std::size_t i = 0; i < s.gt_stamps.size(); ++i)
        s.oxts.push_back(read_oxts(join(join(dir, "data"), frame_file(i, ".txt"))));
    s.gt = oxts_to_poses(s.oxts);
    frames.agree(s.gt_stamps.size(), join(dir, "timestamps.txt"), "timestamps");
}

/// Rectified cam0 <- velodyne, and body (OXTS/IMU) <- rectified cam0.
void set_extrinsics(const RawCalibration& c, KittiSequence& s) {
    const Eigen::Isometry3d T_velo_imu = c.imu_to_velo.rigid();
    const Eigen::Isometry3d T_cam_velo = c.velo_to_cam.rigid();
    const Eigen::Isometry3d R_rect = rigid_from_rows(c.cam_to_cam.get("R_rect_00", 9).data());
    s.T_cam0_velo = R_rect * T_cam_velo;
    s.T_body_cam0 = (s.T_cam0_velo * T_velo_imu).inverse();
}

/// image_00 .. image_03 that are there: gray 0, 1 and colour 2, 3, with P_rect_0i.
void read_cameras(const std::string& drive, const KittiCalib& cam_to_cam, KittiSequence& s,
                  FrameCount& frames) {
    for (int i = 0; i < 4; ++i) {
        char name[16], key[16];
        std::snprintf(name, sizeof name, "image_%02d", i);
        std::snprintf(key, sizeof key, "P_rect_%02d", i);
        const std::string dir = join(drive, name), data = join(dir, "data");
        if (!is_dir(dir)) continue;
        KittiCamera cam;
        cam.index = i;
        cam.name = name;
        cam.stamps = read_datetimes(join(dir, "timestamps.txt"));
        frames.agree(cam.stamps.size(), join(dir, "timestamps.txt"), "timestamps");
        for (std::size_t k = 0; k < cam.stamps.size(); ++k) {
            cam.files.push_back(join(data, frame_file(k, ".png")));
            require_file(cam.files.back(), "image");
        }
        require_count(list_files(data, ".png").size(), cam.stamps.size(), data, "images");
        cam.format = i < 2 ? stream::PixelFormat::Mono8 : stream::PixelFormat::Rgb8;
        cam.P = cam_to_cam.get(key, 12);
        s.cameras.push_back(std::move(cam));
    }
}

/// velodyne_points/: scans, their stamps (the sensor facing forward), and their periods from
/// timestamps_start/end.txt when both are there (else 0.1 s).
void read_velodyne_folder(const std::string& dir, KittiSequence& s, FrameCount& frames) {
    s.scan_stamps = read_datetimes(join(dir, "timestamps.txt"));
    frames.agree(s.scan_stamps.size(), join(dir, "timestamps.txt"), "timestamps");
    const std::string start_file = join(dir, "timestamps_start.txt"),
                      end_file = join(dir, "timestamps_end.txt");
    std::vector<std::int64_t> start, end;
    if (is_file(start_file) && is_file(end_file)) {
        start = read_datetimes(start_file);
        end = read_datetimes(end_file);
        require_count(start.size(), s.scan_stamps.size(), start_file, "timestamps");
        require_count(end.size(), s.scan_stamps.size(), end_file, "timestamps");
    }
    const std::string data = join(dir, "data");
    for (std::size_t k = 0; k < s.scan_stamps.size(); ++k) {
        s.scans.push_back(join(data, frame_file(k, ".bin")));
        require_file(s.scans.back(), "Velodyne scan");
        s.scan_period_s.push_back(start.empty() ? 0.1 : (end[k] - start[k]) * 1e-9);
    }
    require_count(list_files(data, ".bin").size(), s.scan_stamps.size(), data, "scans");
}

} // namespace

KittiSequence plan_raw_drive(const KittiOptions& o) {
    KittiSequence s;
    s.layout = KittiLayout::Raw;
    s.name = folder_name(o.path);
    const RawCalibration calib = read_raw_calibration(o.path);
    FrameCount frames;
    read_oxts_folder(join(o.path, "oxts"), s, frames);
    set_extrinsics(calib, s);
    if (o.images) read_cameras(o.path, calib.cam_to_cam, s, frames);
    const std::string velo_dir = join(o.path, "velodyne_points");
    if (o.lidar && is_dir(velo_dir)) read_velodyne_folder(velo_dir, s, frames);
    if (!frames.known())
        throw DatasetError(o.path + ": no oxts/, image_0x/ or velodyne_points/ folder with timestamps.txt");
    s.frames = frames.value();
    return s;
}

} // namespace slamfuse::datasets
