// KITTI on the shared slices: counts, calibration, the OXTS conversion computed here independently,
// LiDAR points against the .bin bytes, images against their size, odometry poses against poses/03.txt.
#include "datasets/readers/kitti/kitti.hpp"
#include "helpers.hpp"
#include "support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>

using namespace slamfuse;
using M3 = std::array<std::array<double, 3>, 3>;

namespace {

const std::string kRaw = "/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync";
const std::string kOdo = "/kitti/odometry/dataset";

M3 mul(const M3& a, const M3& b) {
    M3 c{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                c[i][j] += a[i][k] * b[k][j];
    return c;
}
M3 transpose(const M3& a) {
    M3 t{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            t[i][j] = a[j][i];
    return t;
}
/// Rotation matrix of a unit quaternion (x, y, z, w).
M3 from_quat(const std::array<double, 4>& q) {
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
             {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
             {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

/// The devkit's convertOxtsToPose.m, written out: Mercator position, R = Rz Ry Rx, relative to packet 0.
struct DevkitPose {
    M3 R;
    std::array<double, 3> t;
};
std::vector<DevkitPose> devkit_poses(const std::string& oxts_dir, int count) {
    const double pi = 3.14159265358979323846, er = 6378137.0;
    std::vector<DevkitPose> raw;
    double scale = 0;
    for (int i = 0; i < count; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "/data/%010d.txt", i);
        std::ifstream in(oxts_dir + name);
        double lat, lon, alt, roll, pitch, yaw;
        in >> lat >> lon >> alt >> roll >> pitch >> yaw;
        REQUIRE(in.good());
        if (i == 0) scale = std::cos(lat * pi / 180.0);
        const double tx = scale * lon * pi * er / 180.0;
        const double ty = scale * er * std::log(std::tan((90.0 + lat) * pi / 360.0));
        const M3 Rx{{{1, 0, 0}, {0, std::cos(roll), -std::sin(roll)}, {0, std::sin(roll), std::cos(roll)}}};
        const M3 Ry{
            {{std::cos(pitch), 0, std::sin(pitch)}, {0, 1, 0}, {-std::sin(pitch), 0, std::cos(pitch)}}};
        const M3 Rz{{{std::cos(yaw), -std::sin(yaw), 0}, {std::sin(yaw), std::cos(yaw), 0}, {0, 0, 1}}};
        raw.push_back({mul(Rz, mul(Ry, Rx)), {tx, ty, alt}});
    }
    // pose_i = T_0^-1 T_i = [R0^T Ri, R0^T (ti - t0)]
    std::vector<DevkitPose> out;
    const M3 R0t = transpose(raw[0].R);
    for (const auto& p : raw) {
        DevkitPose r;
        r.R = mul(R0t, p.R);
        const std::array<double, 3> d{p.t[0] - raw[0].t[0], p.t[1] - raw[0].t[1], p.t[2] - raw[0].t[2]};
        for (int i = 0; i < 3; ++i)
            r.t[i] = R0t[i][0] * d[0] + R0t[i][1] * d[1] + R0t[i][2] * d[2];
        out.push_back(r);
    }
    return out;
}

} // namespace

TEST_CASE("kitti raw: 40 frames, calibration, OXTS poses as the devkit computes them") {
    const std::string dir = test::data_dir(kRaw);
    const auto c =
        test::convert([&](auto& ctx) { return datasets::convert_kitti(test::kitti_options(dir), ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == 40);
    CHECK(c.info.dataset == "kitti");
    CHECK(c.info.sequence == "2011_09_26_drive_0013_sync");
    CHECK(c.info.extra.at("layout") == "raw");

    const auto& cam0 = c.sensor("image_00");
    const auto& cam1 = c.sensor("image_01");
    CHECK(cam0.width == 1242);
    CHECK(cam0.height == 375);
    CHECK(cam0.format == stream::PixelFormat::Mono8);
    // P_rect_00 of calib_cam_to_cam.txt: 7.215377e+02 0 6.095593e+02 / 0 7.215377e+02 1.728540e+02.
    CHECK(cam0.intrinsics[0] == doctest::Approx(721.5377));
    CHECK(cam0.intrinsics[1] == doctest::Approx(721.5377));
    CHECK(cam0.intrinsics[2] == doctest::Approx(609.5593));
    CHECK(cam0.intrinsics[3] == doctest::Approx(172.8540));
    // The right camera sits at x = +0.537 m (P_rect_01(0,3) / fx = -387.5744 / 721.5377 = -0.53715) in cam0's
    // frame: the difference of their positions in the body frame has that length.
    double d2 = 0;
    for (int i = 0; i < 3; ++i)
        d2 += std::pow(cam1.T_body_sensor.t[i] - cam0.T_body_sensor.t[i], 2);
    CHECK(std::sqrt(d2) == doctest::Approx(387.5744 / 721.5377).epsilon(1e-9));
    const auto& pair = c.sensor("stereo_gray");
    CHECK(pair.members == std::vector<std::uint16_t>{cam0.id, cam1.id});
    const auto& velo = c.sensor("velodyne");
    CHECK(velo.beams == 64);

    // Ground truth: frame 0 is the identity; frames 1..4 and 39 against the devkit formulas above.
    const auto& gt_sensor = [&]() -> const stream::SensorInfo& {
        for (const auto& [id, s] : c.sensors)
            if (s.kind == stream::SensorKind::GroundTruth) return s;
        throw std::runtime_error("no ground truth");
    }();
    const auto gt = c.of(stream::RecordType::GroundTruthPose, gt_sensor.id);
    REQUIRE(gt.size() == 40);
    const auto expected = devkit_poses(dir + "/oxts", 40);
    for (int f : {0, 1, 2, 3, 4, 39}) {
        CAPTURE(f);
        const auto p = test::pose_of(*gt[f]).pose;
        CHECK(gt[f]->meta.frame_id == static_cast<std::uint64_t>(f));
        for (int i = 0; i < 3; ++i)
            CHECK(p.t[i] == doctest::Approx(expected[f].t[i]).epsilon(1e-9).scale(1));
        const M3 R = from_quat(p.q);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                CHECK(R[i][j] == doctest::Approx(expected[f].R[i][j]).epsilon(1e-9).scale(1));
    }
    // 45.4 m of driving (data README): the last frame is about that far from the first along a near-straight
    // road.
    const auto last = test::pose_of(*gt[39]).pose;
    CHECK(std::hypot(last.t[0], last.t[1]) == doctest::Approx(45.4).epsilon(0.05));
    // Stamps: oxts/timestamps.txt line 1 is 2011-09-26 13:10:51.175862102.
    CHECK(gt[0]->meta.stamp_ns == 1317042651175862102);
}

TEST_CASE("kitti raw: LiDAR points are the .bin values with rings and times, images have their pixels") {
    const std::string dir = test::data_dir(kRaw);
    const auto c =
        test::convert([&](auto& ctx) { return datasets::convert_kitti(test::kitti_options(dir), ctx); });
    const auto& velo = c.sensor("velodyne");
    const auto scans = c.of(stream::RecordType::PointCloud, velo.id);
    REQUIRE(scans.size() == 40);
    const auto pts = test::points_of(*scans[0]);
    const auto bytes = test::read_file(dir + "/velodyne_points/data/0000000000.bin");
    REQUIRE(pts.size() * 16 == bytes.size());
    CHECK(pts.size() == 115267);
    for (std::size_t i : {std::size_t{0}, std::size_t{1000}, pts.size() - 1}) {
        float v[4];
        std::memcpy(v, bytes.data() + 16 * i, 16);
        CHECK(pts[i].x == v[0]);
        CHECK(pts[i].y == v[1]);
        CHECK(pts[i].z == v[2]);
        CHECK(pts[i].intensity == v[3]);
    }
    // Rings go 0..63 in file order; the first laser looks up (elevation about +2 deg), the last down (-24
    // deg).
    CHECK(pts.front().ring == 0);
    CHECK(pts.back().ring == 63);
    for (std::size_t i = 1; i < pts.size(); ++i)
        REQUIRE(pts[i].ring >= pts[i - 1].ring);
    const double up =
        std::atan2(pts.front().z, std::hypot(pts.front().x, pts.front().y)) * 180 / 3.14159265358979;
    const double down =
        std::atan2(pts.back().z, std::hypot(pts.back().x, pts.back().y)) * 180 / 3.14159265358979;
    CHECK(up == doctest::Approx(2.0).epsilon(0.5));
    CHECK(down == doctest::Approx(-23.6).epsilon(0.05));
    // Times lie within half a sweep of the stamp: (end - start) / 2 = (51.209814938 - 51.106324297) / 2 s.
    const double half = (0.209814938 - 0.106324297) / 2;
    for (const auto& p : pts)
        REQUIRE(std::abs(p.time) <= half + 1e-6);
    CHECK(scans[0]->meta.stamp_ns == 1317042651158069617);

    const auto images = c.of(stream::RecordType::Image, c.sensor("image_00").id);
    REQUIRE(images.size() == 40);
    const auto img = test::image_of(*images[7]);
    CHECK(img.width == 1242);
    CHECK(img.height == 375);
    CHECK(images[7]->meta.frame_id == 7);
    // A PNG decodes to something with texture: not one flat value.
    std::uint8_t lo = 255, hi = 0;
    for (std::size_t i = 0; i < img.data_size(); ++i)
        lo = std::min(lo, img.data[i]), hi = std::max(hi, img.data[i]);
    CHECK(hi - lo > 100);
}

TEST_CASE("kitti odometry: 5 stereo pairs, P0/P1, poses of 03.txt, nominal stamps without times.txt") {
    const std::string dir = test::data_dir(kOdo) + "/sequences/03";
    const auto c =
        test::convert([&](auto& ctx) { return datasets::convert_kitti(test::kitti_options(dir), ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == 5);
    CHECK(c.info.extra.at("layout") == "odometry");
    REQUIRE(c.warnings.size() == 1);
    CHECK(c.warnings[0].find("times.txt") != std::string::npos);
    const auto& cam1 = c.sensor("image_1");
    CHECK(cam1.intrinsics[0] == doctest::Approx(721.5377));
    CHECK(cam1.T_body_sensor.t[0] == doctest::Approx(387.5744 / 721.5377)); // body = cam0
    CHECK(c.of(stream::RecordType::Image, c.sensor("image_0").id).size() == 5);
    CHECK(c.of(stream::RecordType::Image, cam1.id).size() == 5);
    const auto gt = c.of(stream::RecordType::GroundTruthPose, c.sensor("poses").id);
    REQUIRE(gt.size() == 5);
    const auto rows = test::text_rows(test::data_dir(kOdo) + "/poses/03.txt");
    for (std::size_t f : {std::size_t{0}, std::size_t{4}}) {
        const auto p = test::pose_of(*gt[f]).pose;
        CHECK(p.t[0] == doctest::Approx(std::stod(rows[f][3])));
        CHECK(p.t[1] == doctest::Approx(std::stod(rows[f][7])));
        CHECK(p.t[2] == doctest::Approx(std::stod(rows[f][11])));
        const M3 R = from_quat(p.q);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                CHECK(R[i][j] == doctest::Approx(std::stod(rows[f][4 * i + j])).scale(1).epsilon(1e-5));
        CHECK(gt[f]->meta.stamp_ns == static_cast<std::int64_t>(f) * 100'000'000);
    }
}

TEST_CASE("kitti odometry: Velodyne scans, Tr, times.txt and poses in a layout built from the raw slice") {
    // sequences/07/velodyne/00000k.bin link to the raw drive's scans 0..4 (the shared data has no
    // odometry Velodyne files); Tr, times.txt and poses/07.txt are written here with known values.
    const std::string root = test::temp_dir() + "/dataset";
    const std::string seq = root + "/sequences/07";
    const std::string raw = test::data_dir(kRaw) + "/velodyne_points/data";
    std::filesystem::create_directories(seq + "/velodyne");
    std::filesystem::create_directories(root + "/poses");
    std::ofstream times(seq + "/times.txt"), poses(root + "/poses/07.txt");
    for (int k = 0; k < 5; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "/%06d.bin", k);
        std::filesystem::create_symlink(raw + "/000000000" + std::to_string(k) + ".bin",
                                        seq + "/velodyne" + name);
        times << "0." << 1035 * k << "\n"; // 0.0, 0.1035, 0.2070, ... s
        // cam0 rotated about y by a = 0.1 k, at (k, 0, 2k): rows of [R | t].
        const double a = 0.1 * k, c = std::cos(a), s = std::sin(a);
        char line[256];
        std::snprintf(line, sizeof line, "%.17g 0 %.17g %d 0 1 0 0 %.17g 0 %.17g %d\n", c, s, k, -s, c,
                      2 * k);
        poses << line;
    }
    times.close();
    poses.close();
    std::ofstream(seq + "/calib.txt") << "P0: 718.856 0 607.1928 0 0 718.856 185.2157 0 0 0 1 0\n"
                                         "Tr: 0 -1 0 0.1 0 0 -1 -0.2 1 0 0 -0.3\n";
    const auto c =
        test::convert([&](auto& ctx) { return datasets::convert_kitti(test::kitti_options(seq), ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == 5);
    CHECK(c.warnings.empty());
    const auto& velo = c.sensor("velodyne");
    // Body = cam0, so T_body_velo = Tr: R rows (0 -1 0), (0 0 -1), (1 0 0).
    CHECK(velo.T_body_sensor.t == std::array<double, 3>{0.1, -0.2, -0.3});
    const M3 R = from_quat(velo.T_body_sensor.q);
    const M3 expected{{{0, -1, 0}, {0, 0, -1}, {1, 0, 0}}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            CHECK(R[i][j] == doctest::Approx(expected[i][j]).scale(1).epsilon(1e-12));
    const auto scans = c.of(stream::RecordType::PointCloud, velo.id);
    REQUIRE(scans.size() == 5);
    for (int k = 0; k < 5; ++k) {
        const auto bytes = test::read_file(raw + "/000000000" + std::to_string(k) + ".bin");
        const auto pts = test::points_of(*scans[std::size_t(k)]);
        CHECK(pts.size() * 16 == bytes.size());
        CHECK(scans[std::size_t(k)]->meta.stamp_ns == k * 103'500'000LL);
    }
    const auto first = test::points_of(*scans[0]);
    float v[4];
    std::memcpy(v, test::read_file(raw + "/0000000000.bin").data(), 16);
    CHECK(first[0].x == v[0]);
    CHECK(first[0].y == v[1]);
    CHECK(first[0].z == v[2]);
    CHECK(first[0].intensity == v[3]);
    CHECK(first[0].ring == 0);
    // Poses: q of a rotation about y by a is (0, sin(a / 2), 0, cos(a / 2)).
    const auto gt = c.of(stream::RecordType::GroundTruthPose, c.sensor("poses").id);
    REQUIRE(gt.size() == 5);
    for (int k = 0; k < 5; ++k) {
        const auto p = test::pose_of(*gt[std::size_t(k)]).pose;
        const double sign = p.q[3] < 0 ? -1 : 1;
        CHECK(p.t == std::array<double, 3>{double(k), 0, 2.0 * k});
        CHECK(sign * p.q[1] == doctest::Approx(std::sin(0.05 * k)).scale(1).epsilon(1e-12));
        CHECK(sign * p.q[3] == doctest::Approx(std::cos(0.05 * k)).scale(1).epsilon(1e-12));
        CHECK(p.q[0] == doctest::Approx(0).scale(1).epsilon(1e-12));
        CHECK(p.q[2] == doctest::Approx(0).scale(1).epsilon(1e-12));
        CHECK(gt[std::size_t(k)]->meta.stamp_ns == scans[std::size_t(k)]->meta.stamp_ns);
    }
}
