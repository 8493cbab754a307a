// LiDAR perturbations on real KITTI Velodyne scans (float32 x, y, z, reflectance), read right here.
#include "fuzz/lidar.hpp"
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <fstream>

using namespace slamfuse;
using stream::Point;

namespace {

std::vector<Point> kitti_scan(int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "%010d.bin", frame);
    const std::string path =
        test::data_dir("kitti/raw/2011_09_26/2011_09_26_drive_0013_sync/velodyne_points/data/") + name;
    std::ifstream in(path, std::ios::binary);
    REQUIRE_MESSAGE(in, "cannot read " << path << " (set SLAM_DATA)");
    std::vector<Point> points;
    float v[4];
    while (in.read(reinterpret_cast<char*>(v), sizeof v))
        points.push_back({v[0], v[1], v[2], v[3], 0, 0, 0});
    REQUIRE(points.size() > 100000);
    return points;
}
double range(const Point& p) {
    return std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
}
std::vector<Point> apply(const std::string& kind, const fuzz::Values& v, std::vector<Point> points,
                         std::uint64_t seed = 1) {
    fuzz::perturb_lidar(kind, v, points, seed);
    return points;
}

} // namespace

TEST_CASE("fuzz lidar: dropout 0.3 keeps 70% of a real scan's points, the kept ones unchanged and in order") {
    for (int frame : {0, 20}) {
        const auto scan = kitti_scan(frame);
        const auto kept = apply("dropout", {{"probability", 0.3}}, scan, frame);
        CHECK(double(kept.size()) / scan.size() == doctest::Approx(0.7).epsilon(0.02));
        std::size_t j = 0; // kept points are a subsequence of the scan
        for (const auto& p : kept) {
            while (j < scan.size() && !(scan[j] == p))
                ++j;
            REQUIRE(j < scan.size());
            ++j;
        }
    }
}

TEST_CASE(
    "fuzz lidar: range limit keeps exactly the points within it, range noise moves points along their ray") {
    const auto scan = kitti_scan(5);
    std::size_t expected = 0;
    for (const auto& p : scan)
        expected += range(p) >= 5 && range(p) <= 30;
    CHECK(apply("range_limit", {{"min_m", 5}, {"max_m", 30}}, scan).size() == expected);

    const auto noisy = apply("range_noise", {{"stddev_m", 0.05}}, scan, 3);
    REQUIRE(noisy.size() == scan.size()); // 5 cm never pushes a return behind the sensor here
    double sum = 0, sum2 = 0, worst_angle = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const double r0 = range(scan[i]), r1 = range(noisy[i]);
        if (r0 < 1) continue;
        sum += r1 - r0;
        sum2 += (r1 - r0) * (r1 - r0);
        const double dot = (double(scan[i].x) * noisy[i].x + double(scan[i].y) * noisy[i].y +
                            double(scan[i].z) * noisy[i].z) /
                           (r0 * r1);
        worst_angle = std::max(worst_angle, std::acos(std::min(1.0, dot)));
    }
    const double n = double(scan.size());
    CHECK(std::abs(sum / n) < 0.002);
    CHECK(std::sqrt(sum2 / n) == doctest::Approx(0.05).epsilon(0.03));
    CHECK(worst_angle < 1e-3);
}

TEST_CASE("fuzz lidar: fog keeps each return with probability exp(-2 alpha r), alpha = 3.912 / visibility") {
    const auto scan = kitti_scan(10);
    const double visibility = 60, alpha = 3.912 / visibility;
    double expected = 0;
    for (const auto& p : scan)
        expected += std::exp(-2 * alpha * range(p));
    const auto foggy =
        apply("fog", {{"visibility_m", visibility}, {"false_return", 0}, {"near_max_m", 5}}, scan, 4);
    CHECK(double(foggy.size()) == doctest::Approx(expected).epsilon(0.02));
    for (const auto& p : foggy)
        CHECK(p.intensity <= 1.0f);

    const auto back =
        apply("fog", {{"visibility_m", visibility}, {"false_return", 1}, {"near_max_m", 5}}, scan, 4);
    std::size_t near = 0, near_before = 0;
    for (const auto& p : back)
        near += range(p) < 5;
    for (const auto& p : scan)
        near_before += range(p) < 5;
    CHECK(near > near_before + (scan.size() - foggy.size()) / 2); // lost returns came back as near clutter
}

TEST_CASE("fuzz lidar: ring dropout removes whole rings, intensity noise has its standard deviation") {
    auto scan = kitti_scan(0);
    for (std::size_t i = 0; i < scan.size(); ++i)
        scan[i].ring = static_cast<std::uint16_t>(i % 64);
    const auto kept = apply("ring_dropout", {{"probability", 0.5}}, scan, 8);
    std::vector<std::size_t> per_ring(64), total(64);
    for (const auto& p : scan)
        ++total[p.ring];
    for (const auto& p : kept)
        ++per_ring[p.ring];
    std::size_t lost_rings = 0;
    for (int r = 0; r < 64; ++r) {
        CHECK((per_ring[r] == 0 || per_ring[r] == total[r]));
        lost_rings += per_ring[r] == 0;
    }
    CHECK(lost_rings > 16);
    CHECK(lost_rings < 48);

    const auto noisy = apply("intensity_noise", {{"stddev", 0.05}}, scan, 2);
    double sum2 = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < scan.size(); ++i)
        if (scan[i].intensity > 0.3) { // far from the clamp at 0
            sum2 += std::pow(noisy[i].intensity - scan[i].intensity, 2);
            ++n;
        }
    REQUIRE(n > 1000);
    CHECK(std::sqrt(sum2 / n) == doctest::Approx(0.05).epsilon(0.05));
}
