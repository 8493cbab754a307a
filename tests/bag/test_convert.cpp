// slam-convert rosbag / newer-college / darpa-subt on a bag written in the test (sample_bag.hpp): the
// expected records follow from the formulas the bag was written with, and from the framing rules of
// lib/datasets/readers/rosbag/rosbag.hpp worked out by hand below.
#include "bag_files.hpp"
#include "datasets/readers/rosbag/rosbag.hpp"
#include "helpers.hpp"
#include "sample_bag.hpp"
#include "stream/pixels.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

using namespace slamfuse;
using stream::RecordType;

namespace {

const std::string& sample_path() {
    return test::sample_bag("convert.bag");
}

datasets::RosbagOptions generic() {
    datasets::RosbagOptions o;
    o.path = sample_path();
    o.topics = {"/os_cloud_node/points", "/camera/image_raw", "/imu/data", "/ground_truth", ""};
    return o;
}

constexpr std::int64_t kMs = 1'000'000;

} // namespace

TEST_CASE("rosbag: one frame per scan, the image within half a period, IMU and poses batched") {
    const test::Converted c =
        test::convert([](auto& ctx) { return datasets::convert_rosbag(generic(), ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == 5);
    CHECK(c.info.dataset == "rosbag");
    CHECK(c.info.sequence == "convert");
    const auto& lidar = c.sensor("/os_cloud_node/points");
    CHECK(lidar.kind == stream::SensorKind::Lidar);
    CHECK(lidar.beams == 4);
    CHECK(lidar.rate_hz == doctest::Approx(10));
    const auto& cam = c.sensor("/camera/image_raw");
    CHECK(cam.width == 4);
    CHECK(cam.height == 3);
    CHECK(cam.format == stream::PixelFormat::Mono8);

    const auto clouds = c.of(RecordType::PointCloud, lidar.id);
    REQUIRE(clouds.size() == 5);
    for (int k = 0; k < 5; ++k) {
        const auto& r = *clouds[std::size_t(k)];
        CHECK(r.meta.frame_id == std::uint64_t(k));
        CHECK(r.meta.stamp_ns == test::kBagT0 + k * 100 * kMs);
        const auto pts = test::points_of(r);
        REQUIRE(pts.size() == 4); // the NaN and the zero point are left out
        for (int i = 0; i < 4; ++i) {
            CHECK(pts[std::size_t(i)].x == float(k + 0.25 * i));
            CHECK(pts[std::size_t(i)].y == float(-i));
            CHECK(pts[std::size_t(i)].intensity == float(10 * i));
            CHECK(pts[std::size_t(i)].time == doctest::Approx(0.001 * i));
            CHECK(pts[std::size_t(i)].ring == i);
        }
    }
    const auto images = c.of(RecordType::Image, cam.id);
    REQUIRE(images.size() == 5);
    for (int k = 0; k < 5; ++k) {
        const auto& r = *images[std::size_t(k)];
        CHECK(r.meta.frame_id == std::uint64_t(k));
        CHECK(r.meta.stamp_ns == test::kBagT0 + k * 100 * kMs + 10 * kMs);
        const stream::Image im = test::image_of(r);
        CHECK(im.data[0] == 10 * k);
        CHECK(im.data[2 * im.stride + 3] == 10 * k + 11);
    }
    // IMU every 10 ms from t0 - 50 ms: frame 0 takes j = 0..5 (stamp <= t0), frame k the 10 samples in
    // (t0 + (k-1) 100 ms, t0 + k 100 ms]; j = 46..59 come after the last frame.
    const auto imu = c.of(RecordType::Imu, c.sensor("/imu/data").id);
    REQUIRE(imu.size() == 5);
    CHECK(test::imu_of(*imu[0]).size() == 6);
    for (int k = 1; k < 5; ++k)
        CHECK(test::imu_of(*imu[std::size_t(k)]).size() == 10);
    const auto s = test::imu_of(*imu[2]);
    CHECK(s[0].stamp_ns == test::kBagT0 + 110 * kMs); // j = 16
    CHECK(s[0].gyro[0] == doctest::Approx(0.16));
    CHECK(s[0].accel[2] == doctest::Approx(9.826));
    CHECK(std::find(c.warnings.begin(), c.warnings.end(),
                    "14 IMU samples after the last frame are left out") != c.warnings.end());
    // Poses every 50 ms from t0 - 50 ms: 2 per frame, and j = 10, 11 (after the last scan) in frame 4.
    const auto gt = c.of(RecordType::GroundTruthPose, c.sensor("groundtruth").id);
    REQUIRE(gt.size() == 12);
    CHECK(gt[11]->meta.frame_id == 4);
    CHECK(gt[3]->meta.frame_id == 1);
    const auto p = test::pose_of(*gt[3]).pose; // j = 3
    CHECK(p.t[0] == doctest::Approx(0.3));
    CHECK(p.t[2] == doctest::Approx(-1.5));
    CHECK(p.q[2] == doctest::Approx(std::sin(0.15)));
}

TEST_CASE("rosbag --sync-hz: frames on a common clock, nearest messages, interpolated ground truth") {
    datasets::RosbagOptions o = generic();
    o.sync_hz = 5;
    const test::Converted c = test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); });
    REQUIRE(c.complete);
    // Span covered by both data topics: [t0 + 10 ms, t0 + 400 ms]; ticks every 200 ms from its start.
    REQUIRE(c.frames == 2);
    const auto clouds = c.of(RecordType::PointCloud, c.sensor("/os_cloud_node/points").id);
    REQUIRE(clouds.size() == 2);
    CHECK(clouds[0]->meta.stamp_ns == test::kBagT0); // scan 0, 10 ms from the tick
    CHECK(clouds[1]->meta.stamp_ns == test::kBagT0 + 200 * kMs);
    const auto images = c.of(RecordType::Image, c.sensor("/camera/image_raw").id);
    REQUIRE(images.size() == 2);
    CHECK(images[1]->meta.stamp_ns == test::kBagT0 + 210 * kMs);
    CHECK(c.sensor("/os_cloud_node/points").rate_hz == 5);
    // One pose per frame at the tick: t0 + 10 ms is a fifth of the way from j = 1 to j = 2, so x = 0.12,
    // z = -0.6, and the rotation about z 0.12 rad.
    const auto gt = c.of(RecordType::GroundTruthPose, c.sensor("groundtruth").id);
    REQUIRE(gt.size() == 2);
    CHECK(gt[0]->meta.stamp_ns == test::kBagT0 + 10 * kMs);
    const auto p = test::pose_of(*gt[0]).pose;
    CHECK(p.t[0] == doctest::Approx(0.12));
    CHECK(p.t[1] == doctest::Approx(2));
    CHECK(p.t[2] == doctest::Approx(-0.6));
    CHECK(p.q[2] == doctest::Approx(std::sin(0.06)));
    CHECK(p.q[3] == doctest::Approx(std::cos(0.06)));
    // IMU samples are not resampled: every sample up to the last tick is kept, at its own stamp and 100 Hz
    // rate, in the frame it precedes. Frame 0 (tick t0 + 10 ms) takes j = 0..6, frame 1 (t0 + 210 ms)
    // j = 7..26; the 33 samples after it are left out.
    const auto& imu_sensor = c.sensor("/imu/data");
    CHECK(imu_sensor.rate_hz == doctest::Approx(100));
    const auto imu = c.of(RecordType::Imu, imu_sensor.id);
    REQUIRE(imu.size() == 2);
    CHECK(test::imu_of(*imu[0]).size() == 7);
    const auto batch = test::imu_of(*imu[1]);
    REQUIRE(batch.size() == 20);
    for (int j = 7; j <= 26; ++j) {
        const auto& m = batch[std::size_t(j - 7)];
        CHECK(m.stamp_ns == test::kBagT0 - 50 * kMs + j * 10 * kMs);
        CHECK(m.gyro[0] == doctest::Approx(0.01 * j));
        CHECK(m.accel[2] == doctest::Approx(9.81 + 0.001 * j));
    }
    CHECK(std::find(c.warnings.begin(), c.warnings.end(),
                    "33 IMU samples after the last frame are left out") != c.warnings.end());
}

TEST_CASE("depth images and a tf ground truth") {
    datasets::RosbagOptions o = generic();
    o.topics.image = "/camera/depth";
    o.topics.pose = "/tf@base_link";
    const test::Converted c = test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); });
    const auto& d = c.sensor("/camera/depth");
    CHECK(d.kind == stream::SensorKind::Depth);
    CHECK(d.format == stream::PixelFormat::Depth16);
    const auto depth = c.of(RecordType::Depth, d.id);
    REQUIRE(depth.size() == 5);
    const stream::Image im = test::image_of(*depth[3]);
    std::uint16_t v = 0;
    std::memcpy(&v, im.data + 2, 2);
    CHECK(v == 1004);
    CHECK(c.of(RecordType::GroundTruthPose, c.sensor("groundtruth").id).size() == 12);
}

TEST_CASE("keep-encoded: a CompressedImage topic goes in as its PNG bytes, decoded it has the bag's pixels") {
    datasets::RosbagOptions o = generic();
    o.topics.image = "/camera/compressed";
    const auto convert = [&](bool keep_encoded) {
        return test::convert([&](auto& ctx) {
            ctx.keep_encoded = keep_encoded;
            return datasets::convert_rosbag(o, ctx);
        });
    };
    // The PNG sizes of the messages, read with Debian's python3-rosbag (nothing of slamfuse).
    const test::Run sizes =
        test::sh("/usr/bin/python3 -c 'import rosbag, sys\n"
                 "for _, m, _ in rosbag.Bag(sys.argv[1]).read_messages([\"/camera/compressed\"]):"
                 " print(len(m.data))' '" +
                 sample_path() + "'");
    REQUIRE_MESSAGE(sizes.exit_code == 0, sizes.err);
    std::istringstream size_lines(sizes.out);
    for (const bool keep : {false, true}) {
        CAPTURE(keep);
        const test::Converted c = convert(keep);
        REQUIRE(c.complete);
        const auto& cam = c.sensor("/camera/compressed");
        CHECK(cam.format == stream::PixelFormat::Mono8);
        const auto images = c.of(RecordType::Image, cam.id);
        REQUIRE(images.size() == 5);
        stream::PixelBuffer buffer;
        for (int k = 0; k < 5; ++k) {
            const stream::Image view = test::image_of(*images[std::size_t(k)]);
            CHECK(images[std::size_t(k)]->meta.stamp_ns == test::kBagT0 + k * 100 * kMs + 10 * kMs);
            if (keep) {
                std::size_t png_size = 0;
                size_lines >> png_size;
                CHECK(view.encoding == stream::ImageEncoding::Png);
                CHECK(view.encoded_size == png_size);
            } else {
                CHECK(view.encoding == stream::ImageEncoding::Raw);
            }
            // The sample's pixel (row r, column c) of message k is 10 k + 4 r + c.
            const stream::Image im = stream::pixels(view, buffer, 0);
            REQUIRE(im.width == 4);
            REQUIRE(im.height == 3);
            for (int r = 0; r < 3; ++r)
                for (int col = 0; col < 4; ++col)
                    CHECK(im.data[std::size_t(r) * im.stride + std::size_t(col)] == 10 * k + 4 * r + col);
        }
    }
}

TEST_CASE("newer-college and darpa-subt: default topics") {
    datasets::RosbagOptions nc;
    nc.path = sample_path();
    nc.dataset = "newer-college";
    const test::Converted a = test::convert([&](auto& ctx) { return datasets::convert_rosbag(nc, ctx); });
    CHECK(a.info.dataset == "newer-college");
    CHECK(a.frames == 5);
    CHECK(a.sensors.size() == 1); // /os_cloud_node/points only: no default camera, IMU or pose topic here
    CHECK(a.sensor("/os_cloud_node/points").kind == stream::SensorKind::Lidar);

    datasets::RosbagOptions subt = nc;
    subt.dataset = "darpa-subt";
    const test::Converted b = test::convert([&](auto& ctx) { return datasets::convert_rosbag(subt, ctx); });
    CHECK(b.frames == 2); // /velodyne_points has 2 scans
    CHECK(b.sensor("/velodyne_points").beams == 16);
    CHECK(b.sensor("/imu/data").kind == stream::SensorKind::Imu);
    CHECK(b.sensors.size() == 2); // no MultiSense camera here; no pose topic by default
}

TEST_CASE("darpa-subt: topics under the robot's namespace, as the SubT reference bags name them") {
    datasets::RosbagOptions o;
    o.path = test::subt_bag();
    o.dataset = "darpa-subt";
    const test::Converted c = test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == test::kCalibratedScans);
    CHECK(c.info.extra.at("lidar_topic") == "/sherman/lidar_points");
    CHECK(c.info.extra.at("image_topic") == "/sherman/multisense/left/image_rect_color");
    CHECK(c.info.extra.at("imu_topic") == "/sherman/imu/data");
    CHECK(c.sensors.size() == 3); // /sherman/odom is odometry, not ground truth: not taken
    CHECK(test::points_of(*c.of(RecordType::PointCloud, c.sensor("/sherman/lidar_points").id)[2])[0].x == 4);
    CHECK(std::find(c.warnings.begin(), c.warnings.end(),
                    o.path + ": no pose topic (and no --groundtruth); no ground truth") != c.warnings.end());
}

TEST_CASE("bad input: one error line naming the bag or topic, exit 1, no end record") {
    const std::string dir = test::temp_dir();
    const auto run = [&](const std::string& args, const std::string& names) {
        const std::string out = dir + "/out.slf";
        const auto r = test::sh(test::bin("slam-convert") + " " + args + " -o " + out);
        const auto info = test::sh(test::bin("slam-convert") + " info -i " + out);
        CAPTURE(args);
        CAPTURE(r.err);
        CHECK(r.exit_code == 1);
        CHECK(r.err.rfind("slam-convert: error: ", 0) == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(r.err.find(names) != std::string::npos);
        CHECK(info.exit_code == 3);
    };
    const std::string bag = sample_path();
    run("rosbag " + dir + "/missing.bag", dir + "/missing.bag");
    test::write_file(dir + "/corrupt.bag", std::vector<std::byte>(100, std::byte{'x'}));
    run("rosbag " + dir + "/corrupt.bag", dir + "/corrupt.bag: not a readable ROS 1 bag");
    run("rosbag " + bag + " --lidar-topic /nope", bag + ": no topic /nope (topics: ");
    run("rosbag " + bag + " --lidar-topic /os_cloud_node/points --imu-topic /camera/rgb",
        bag + ": topic /camera/rgb (--imu-topic) is sensor_msgs/Image, not Imu");
    run("rosbag " + bag,
        bag + ": no PointCloud2 or Image topic chosen (--lidar-topic, --image-topic; the bag has "
              "/camera/compressed, /camera/depth, ");
    run("rosbag " + bag + " --lidar-topic /os_cloud_node/points --pose-topic /tf", "several child frames");
}
