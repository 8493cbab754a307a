// The extracted Newer College / DARPA SubT layout (PCD scans, images, groundtruth.csv), written in the
// test with known values; framing as for bags (docs/datasets.md).
#include "datasets/common/text.hpp"
#include "datasets/readers/extracted.hpp"
#include "helpers.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

using namespace slamfuse;
using stream::RecordType;
namespace fs = std::filesystem;

namespace {

/// Scan k: points i = 0..2 at x = k + i, y = 0.5 i, z = -1, intensity 7 i, t = 1000 i ns, ring i; an
/// ASCII file (with one NaN point) for k = 0, 2, a binary one for k = 1. Stamps 1000 s + k * 100 ms.
std::string write_layout() {
    const std::string dir = test::temp_dir() + "/nc_extracted";
    fs::create_directories(dir + "/ouster_scan");
    fs::create_directories(dir + "/images");
    for (int k = 0; k < 3; ++k) {
        const std::string name = dir + "/ouster_scan/cloud_1000_" + std::to_string(k * 100'000'000) + ".pcd";
        std::ofstream f(name, std::ios::binary);
        const bool binary = k == 1;
        f << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity t ring\nSIZE 4 4 4 4 4 2\nTYPE F F F F U U\n"
          << "COUNT 1 1 1 1 1 1\nWIDTH " << (binary ? 3 : 4) << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS "
          << (binary ? 3 : 4) << "\nDATA " << (binary ? "binary" : "ascii") << "\n";
        for (int i = 0; i < 3; ++i) {
            const float v[4] = {float(k + i), 0.5f * i, -1.0f, 7.0f * i};
            const std::uint32_t t = std::uint32_t(1000 * i);
            const std::uint16_t ring = std::uint16_t(i);
            if (binary) {
                f.write(reinterpret_cast<const char*>(v), 16);
                f.write(reinterpret_cast<const char*>(&t), 4);
                f.write(reinterpret_cast<const char*>(&ring), 2);
            } else {
                f << v[0] << " " << v[1] << " " << v[2] << " " << v[3] << " " << t << " " << ring << "\n";
            }
        }
        if (!binary) f << "nan nan nan 0 0 0\n";
        cv::Mat img(2, 4, CV_8UC1);
        for (int c = 0; c < 4; ++c)
            img.col(c).setTo(10 * k + c);
        cv::imwrite(dir + "/images/1000." + std::to_string(k) + "10000000.png",
                    img); // 1000 s + k 100 ms + 10 ms
    }
    std::ofstream gt(dir + "/groundtruth.csv");
    gt << "#sec,nsec,x,y,z,qx,qy,qz,qw\n";
    for (int j = 0; j < 6; ++j)
        gt << "1000," << j * 50'000'000 << "," << j << ",0,0,0,0,0,1\n";
    return dir;
}

} // namespace

TEST_CASE("extracted layout: PCD scans (ascii and binary), PNG images, Newer College groundtruth.csv") {
    datasets::RosbagOptions o;
    o.path = write_layout();
    o.dataset = "newer-college";
    const test::Converted c = test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == 3);
    CHECK(c.info.extra.at("layout") == "extracted");
    const auto& lidar = c.sensor("ouster_scan");
    CHECK(lidar.beams == 3);
    const auto clouds = c.of(RecordType::PointCloud, lidar.id);
    REQUIRE(clouds.size() == 3);
    for (int k = 0; k < 3; ++k) {
        CHECK(clouds[std::size_t(k)]->meta.stamp_ns == 1'000'000'000'000 + k * 100'000'000LL);
        const auto pts = test::points_of(*clouds[std::size_t(k)]);
        REQUIRE(pts.size() == 3); // the NaN point is left out
        for (int i = 0; i < 3; ++i) {
            CHECK(pts[std::size_t(i)].x == float(k + i));
            CHECK(pts[std::size_t(i)].y == 0.5f * i);
            CHECK(pts[std::size_t(i)].intensity == 7.0f * i);
            CHECK(pts[std::size_t(i)].time == doctest::Approx(1e-6 * i));
            CHECK(pts[std::size_t(i)].ring == i);
        }
    }
    const auto& cam = c.sensor("images");
    CHECK(cam.format == stream::PixelFormat::Mono8);
    CHECK(cam.width == 4);
    const auto images = c.of(RecordType::Image, cam.id);
    REQUIRE(images.size() == 3);
    CHECK(images[2]->meta.stamp_ns == 1'000'210'000'000);
    CHECK(test::image_of(*images[2]).data[3] == 23);
    // Poses every 50 ms from 1000 s: frame 0 gets j = 0, frame 1 j = 1, 2, frame 2 j = 3, 4 and j = 5
    // (after the last scan).
    const auto gt = c.of(RecordType::GroundTruthPose, c.sensor("groundtruth").id);
    REQUIRE(gt.size() == 6);
    CHECK(gt[0]->meta.frame_id == 0);
    CHECK(gt[2]->meta.frame_id == 1);
    CHECK(gt[5]->meta.frame_id == 2);
    CHECK(test::pose_of(*gt[4]).pose.t[0] == 4);
}

TEST_CASE("extracted layout: stamps from file names, bad files") {
    CHECK(datasets::stamp_from_file_name("a/cloud_1583836591_182590976.pcd") == 1583836591182590976);
    CHECK(datasets::stamp_from_file_name("1341841873.405959.png") == 1341841873405959000);
    CHECK(datasets::stamp_from_file_name("1403715274312143104.png") == 1403715274312143104);
    CHECK(datasets::stamp_from_file_name("17.png") == 17'000'000'000);
    CHECK_THROWS_WITH_AS(datasets::stamp_from_file_name("d/scan.pcd"),
                         "d/scan.pcd: no timestamp in the file name (SEC_NSEC, SEC.FRACTION or NS)",
                         datasets::DatasetError);
    const std::string dir = test::temp_dir() + "/bad_extracted";
    fs::create_directories(dir + "/pcd");
    std::ofstream(dir + "/pcd/7.pcd")
        << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\n"
           "POINTS 1\nDATA binary_compressed\n";
    const auto r = test::sh(test::bin("slam-convert") + " darpa-subt " + dir + " -o " + dir + "/out.slf");
    CHECK(r.exit_code == 1);
    CHECK(r.err == "slam-convert: error: " + dir +
                       "/pcd/7.pcd: PCL: Corrupted PCD file. The file is smaller than expected!\n");
}
