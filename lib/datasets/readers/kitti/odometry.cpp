// KITTI odometry sequences: dataset/sequences/NN/ and dataset/poses/NN.txt.
#include "datasets/common/files.hpp"
#include "datasets/common/matrices.hpp"
#include "datasets/common/stamps.hpp"
#include "datasets/readers/kitti/calib.hpp"
#include "datasets/readers/kitti/sequence.hpp"
#include "geometry/trajectory_io.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace slamfuse::datasets {
namespace {

/// image_0 .. image_3 that are there: gray 0, 1 and colour 2, 3, with P0 .. P3.
void read_cameras(const std::string& seq, const KittiCalib& calib, KittiSequence& s, FrameCount& frames) {
    for (int i = 0; i < 4; ++i) {
        const std::string dir = join(seq, "image_" + std::to_string(i));
        if (!is_dir(dir)) continue;
        KittiCamera cam;
        cam.index = i;
        cam.name = "image_" + std::to_string(i);
        cam.files = list_files(dir, ".png");
        frames.agree(cam.files.size(), dir, "images");
        cam.format = i < 2 ? stream::PixelFormat::Mono8 : stream::PixelFormat::Rgb8;
        cam.P = calib.get("P" + std::to_string(i), 12);
        s.cameras.push_back(std::move(cam));
    }
}

/// velodyne/ scans (0.1 s each), with Tr (velodyne to cam0) from calib.txt when it is there.
void read_velodyne_folder(const std::string& dir, const KittiCalib& calib, KittiSequence& s,
                          FrameCount& frames, ConvertReport& report) {
    s.scans = list_files(dir, ".bin");
    frames.agree(s.scans.size(), dir, "scans");
    s.scan_period_s.assign(s.scans.size(), 0.1);
    if (calib.has("Tr"))
        s.T_cam0_velo = from_rows_3x4(calib.get("Tr", 12).data());
    else
        report.warnings.push_back(calib.path +
                                  ": no Tr (velodyne to cam0): LiDAR extrinsics left at identity");
}

/// times.txt (seconds), or a nominal 10 Hz when it is missing.
std::vector<std::int64_t> read_times(const std::string& seq, std::size_t frames, ConvertReport& report) {
    const std::string times = join(seq, "times.txt");
    std::vector<std::int64_t> stamps;
    if (!is_file(times)) {
        report.warnings.push_back(times + ": missing; frames stamped at a nominal 10 Hz");
        for (std::size_t i = 0; i < frames; ++i)
            stamps.push_back(static_cast<std::int64_t>(i) * 100'000'000);
        return stamps;
    }
    stamps = read_stamp_lines(times, parse_seconds_ns);
    require_count(stamps.size(), frames, times, "timestamps");
    require_increasing(stamps, times);
    return stamps;
}

/// dataset/poses/NN.txt (cam0 in the first cam0 frame, one a frame), when it is there.
void read_poses(const std::string& seq, const std::vector<std::int64_t>& stamps, KittiSequence& s,
                ConvertReport& report) {
    const fs::path p = fs::path(seq).lexically_normal();
    const std::string poses =
        (p.filename().empty() ? p.parent_path() : p).parent_path().parent_path().string() + "/poses/" +
        s.name + ".txt";
    if (!is_file(poses)) {
        report.warnings.push_back(poses + ": missing; no ground truth");
        return;
    }
    try {
        geometry::ReadOptions ro;
        ro.format = geometry::TrajectoryFormat::Kitti;
        s.gt = geometry::read_trajectory(poses, ro).poses;
    } catch (const geometry::TrajectoryError& e) {
        throw DatasetError(e.what());
    }
    require_count(s.gt.size(), s.frames, poses, "poses");
    s.gt_stamps = stamps;
}

} // namespace

KittiSequence plan_odometry_sequence(const KittiOptions& o, ConvertReport& report) {
    KittiSequence s;
    s.layout = KittiLayout::Odometry;
    s.name = folder_name(o.path);
    const KittiCalib calib = read_kitti_calib(join(o.path, "calib.txt"));
    FrameCount frames;
    if (o.images) read_cameras(o.path, calib, s, frames);
    const std::string velo_dir = join(o.path, "velodyne");
    if (o.lidar && is_dir(velo_dir)) read_velodyne_folder(velo_dir, calib, s, frames, report);
    if (!frames.known()) throw DatasetError(o.path + ": no image_0..3/ or velodyne/ folder");
    s.frames = frames.value();

    const std::vector<std::int64_t> stamps = read_times(o.path, s.frames, report);
    for (auto& cam : s.cameras)
        cam.stamps = stamps;
    if (!s.scans.empty()) s.scan_stamps = stamps;
    read_poses(o.path, stamps, s, report);
    return s;
}

} // namespace slamfuse::datasets
