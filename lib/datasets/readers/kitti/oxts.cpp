#include "datasets/readers/kitti/oxts.hpp"

#include "datasets/common/text.hpp"

#include <cmath>
#include <numbers>

namespace slamfuse::datasets {

OxtsPacket read_oxts(const std::string& path) {
    require_file(path, "OXTS packet");
    const auto lines = read_lines(path);
    if (lines.size() != 1) throw DatasetError(path + ": expected one line of 30 OXTS values");
    const auto v = parse_numbers(lines[0], path);
    if (v.size() != 30)
        throw DatasetError(path + ": " + std::to_string(v.size()) + " OXTS values, expected 30");
    OxtsPacket p;
    p.lat = v[0], p.lon = v[1], p.alt = v[2];
    p.roll = v[3], p.pitch = v[4], p.yaw = v[5];
    p.ax = v[11], p.ay = v[12], p.az = v[13];
    p.wx = v[17], p.wy = v[18], p.wz = v[19];
    return p;
}

std::vector<Eigen::Isometry3d> oxts_to_poses(const std::vector<OxtsPacket>& packets) {
    constexpr double kEarthRadius = 6378137.0;
    constexpr double pi = std::numbers::pi;
    std::vector<Eigen::Isometry3d> poses;
    if (packets.empty()) return poses;
    const double scale = std::cos(packets[0].lat * pi / 180.0);
    Eigen::Isometry3d first_inv = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < packets.size(); ++i) {
        const OxtsPacket& p = packets[i];
        const Eigen::Vector3d t(scale * p.lon * pi * kEarthRadius / 180.0,
                                scale * kEarthRadius * std::log(std::tan((90.0 + p.lat) * pi / 360.0)),
                                p.alt);
        const Eigen::Matrix3d R = (Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(p.pitch, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(p.roll, Eigen::Vector3d::UnitX()))
                                      .toRotationMatrix();
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = R;
        T.translation() = t;
        if (i == 0) first_inv = T.inverse();
        poses.push_back(first_inv * T);
    }
    return poses;
}

} // namespace slamfuse::datasets
