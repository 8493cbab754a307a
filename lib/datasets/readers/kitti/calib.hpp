#pragma once
// KITTI calibration text files: `KEY: n n n ...` per line (calib_cam_to_cam.txt, calib_velo_to_cam.txt,
// calib_imu_to_velo.txt of the raw layout; calib.txt with P0..P3 and Tr of the odometry layout).
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace slamfuse::datasets {

struct KittiCalib {
    std::string path;
    std::map<std::string, std::vector<double>> values;
    bool has(const std::string& key) const { return values.contains(key); }
    /// The numbers of `key`, which must have `count` of them; throws DatasetError naming the file.
    const std::vector<double>& get(const std::string& key, std::size_t count) const;
    /// R (9) and T (3) as an isometry (calib_velo_to_cam.txt, calib_imu_to_velo.txt).
    Eigen::Isometry3d rigid(const std::string& r_key = "R", const std::string& t_key = "T") const;
};

KittiCalib read_kitti_calib(const std::string& path);

/// Intrinsics of a rectified camera from its 3x4 projection matrix P = K [I | t]: fx, fy, cx, cy, and the
/// x offset t_x = P(0,3) / fx (metres; the right camera of a stereo pair has t_x = -baseline).
struct Projection {
    double fx, fy, cx, cy, tx;
};
Projection projection(const std::vector<double>& P);

} // namespace slamfuse::datasets
