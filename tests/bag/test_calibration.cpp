// Bag calibration: CameraInfo intrinsics and /tf_static extrinsics, on a bag written in the test
// (write_calibrated_bag in sample_bag.hpp). Expected values are the bag's own inputs, composed by hand
// below (rotation matrices written out), not computed with the code under test.
#include "bag/bag.hpp"
#include "bag/transforms.hpp"
#include "bag_files.hpp"
#include "datasets/readers/rosbag/calibration.hpp"
#include "datasets/readers/rosbag/rosbag.hpp"
#include "datasets/common/text.hpp"
#include "helpers.hpp"
#include "sample_bag.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace slamfuse;

namespace {

const std::string& calibrated_path() {
    return test::calibrated_bag();
}

datasets::RosbagOptions options() {
    datasets::RosbagOptions o;
    o.path = calibrated_path();
    o.topics = {"/os_cloud_node/points", "/camera/image_raw", "/imu/data", "", ""};
    return o;
}

/// The rotation matrix of a stream pose's quaternion (x, y, z, w), written out.
std::array<std::array<double, 3>, 3> rotation(const stream::Pose& p) {
    const double x = p.q[0], y = p.q[1], z = p.q[2], w = p.q[3];
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
             {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
             {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

void check_pose(const stream::Pose& p, const std::array<double, 3>& t,
                const std::array<std::array<double, 3>, 3>& R) {
    for (int i = 0; i < 3; ++i) {
        CHECK(p.t[std::size_t(i)] == doctest::Approx(t[std::size_t(i)]).epsilon(1e-12));
        for (int j = 0; j < 3; ++j)
            CHECK(rotation(p)[std::size_t(i)][std::size_t(j)] ==
                  doctest::Approx(R[std::size_t(i)][std::size_t(j)]).epsilon(1e-12));
    }
}

bool has_warning(const std::vector<std::string>& warnings, const std::string& part) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

} // namespace

TEST_CASE("Bag: a CameraInfo message and the frame_id of data messages") {
    const bag::Bag b(calibrated_path());
    const bag::CameraInfoMessage c = b.camera_info("/camera/camera_info", 1);
    CHECK(c.stamp_ns == test::kBagT0 + 110'000'000LL);
    CHECK(c.width == 4);
    CHECK(c.height == 3);
    CHECK(c.distortion_model == "plumb_bob");
    CHECK(c.D == std::vector<double>{-0.1, 0.01, 0.001, -0.002, 0.0005});
    CHECK(c.K == std::array<double, 9>{100, 0, 2, 0, 101, 1.5, 0, 0, 1});
    CHECK(c.P == std::array<double, 12>{98, 0, 2.5, 0, 0, 98, 1.25, 0, 0, 0, 1, 0});
    CHECK(c.frame == "camera_optical");
    CHECK(b.frame_id("/os_cloud_node/points", 2) == "os_sensor");
    CHECK(b.frame_id("/imu/data", 0) == "/imu_link");
    CHECK_THROWS_WITH_AS(b.frame_id("/tf_static", 0), doctest::Contains("a TFMessage has no header"),
                         bag::BagError);
    CHECK_THROWS_WITH_AS(b.camera_info("/imu/data", 0),
                         doctest::Contains("is sensor_msgs/Imu, not sensor_msgs/CameraInfo"), bag::BagError);
}

TEST_CASE("transform tree: edges walked down and up, unconnected frames") {
    const bag::Bag b(calibrated_path());
    const bag::TransformTree tree = bag::make_tree(b.poses("/tf_static"));
    CHECK(tree.edges.size() == 5);
    CHECK(bag::has_frame(tree, "camera_optical"));
    CHECK_FALSE(bag::has_frame(tree, "velodyne"));
    // os_sensor in imu_link: up imu_link -> base_link (R_x(pi) is its own inverse, t = -R^T (0, 0, 0.05)
    // = (0, 0, 0.05)), then down to os_sensor: R = R_x(pi) R_z(pi/2), t = R_x(pi) (0.1, 0, 0.3) + (0, 0,
    // 0.05).
    const auto T = bag::lookup(tree, "imu_link", "os_sensor");
    REQUIRE(T);
    check_pose(geometry::to_stream(*T), {0.1, 0, -0.25}, {{{0, -1, 0}, {-1, 0, 0}, {0, 0, -1}}});
    CHECK(bag::lookup(tree, "odom", "odom")->isApprox(geometry::Pose3::Identity()));
    CHECK(bag::lookup(tree, "/imu_link", "os_sensor")->isApprox(*T)); // tf2 drops a leading '/'
    CHECK(bag::frame_name("/base_link") == "base_link");
    CHECK_FALSE(bag::lookup(tree, "base_link", "odom"));
    CHECK_FALSE(bag::lookup(tree, "base_link", "velodyne"));
}

TEST_CASE("the CameraInfo topic beside an image topic") {
    CHECK(datasets::camera_info_topic_for("/camera/image_raw") == "/camera/camera_info");
    CHECK(datasets::camera_info_topic_for("/camera/infra1/image_rect_raw") == "/camera/infra1/camera_info");
    CHECK(datasets::camera_info_topic_for("/camera/image_raw/compressed") == "/camera/camera_info");
    CHECK(datasets::camera_info_topic_for("image") == "/camera_info");
}

TEST_CASE("rosbag: intrinsics from CameraInfo, T_body_sensor from /tf_static relative to base_link") {
    const test::Converted c =
        test::convert([](auto& ctx) { return datasets::convert_rosbag(options(), ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == test::kCalibratedScans);
    CHECK(c.info.extra.at("body_frame") == "base_link");
    CHECK(c.info.extra.at("camera_info_topic") == "/camera/camera_info");
    const auto& cam = c.sensor("/camera/image_raw");
    CHECK(cam.intrinsics == std::array<double, 4>{100, 101, 2, 1.5});
    CHECK(cam.distortion_model == "radtan");
    CHECK(cam.distortion == std::vector<double>{-0.1, 0.01, 0.001, -0.002, 0.0005});
    // base_link -> os_sensor: R_z(pi/2).
    check_pose(c.sensor("/os_cloud_node/points").T_body_sensor, {0.1, 0, 0.3},
               {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}});
    // base_link -> camera_link (translation only) -> camera_optical: the optical axes x, y, z are the
    // link's -y, -z, x, the columns of R.
    check_pose(cam.T_body_sensor, {0.2, 0.05, 0.1}, {{{0, 0, 1}, {-1, 0, 0}, {0, -1, 0}}});
    // base_link -> imu_link: R_x(pi).
    check_pose(c.sensor("/imu/data").T_body_sensor, {0, 0, 0.05}, {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}});
    CHECK_FALSE(has_warning(c.warnings, "intrinsics"));
    CHECK_FALSE(has_warning(c.warnings, "extrinsics"));
}

TEST_CASE("rosbag: rectified images (an image_rect topic) take P's intrinsics and no distortion") {
    datasets::RosbagOptions o = options();
    o.topics.image = "/camera/image_rect";
    const test::Converted c = test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); });
    REQUIRE(c.complete);
    const auto& cam = c.sensor("/camera/image_rect");
    CHECK(cam.intrinsics == std::array<double, 4>{98, 98, 2.5, 1.25});
    CHECK(cam.distortion_model == "none");
    CHECK(cam.distortion.empty());
}

TEST_CASE("rosbag --body-frame imu_link: the extrinsics relative to the IMU") {
    datasets::RosbagOptions o = options();
    o.body_frame = "imu_link";
    const test::Converted c = test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); });
    REQUIRE(c.complete);
    CHECK(c.info.extra.at("body_frame") == "imu_link");
    check_pose(c.sensor("/imu/data").T_body_sensor, {0, 0, 0}, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    // See the transform tree case: R_x(pi) R_z(pi/2), t = (0.1, 0, -0.25).
    check_pose(c.sensor("/os_cloud_node/points").T_body_sensor, {0.1, 0, -0.25},
               {{{0, -1, 0}, {-1, 0, 0}, {0, 0, -1}}});
    // Camera: R_x(pi) times the optical rotation (rows 2 and 3 negated); t = R_x(pi) (0.2, 0.05, 0.1) +
    // (0, 0, 0.05).
    check_pose(c.sensor("/camera/image_raw").T_body_sensor, {0.2, -0.05, -0.05},
               {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}});
}

TEST_CASE("rosbag: ground truth of another frame is moved into the body frame through /tf_static") {
    datasets::RosbagOptions o = options();
    o.topics.pose = "/ground_truth/os_sensor";
    // The converted stream (complete) and its ground-truth poses, one per scan.
    const auto convert = [&](std::vector<stream::Pose>& poses) {
        const test::Converted c = test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); });
        REQUIRE(c.complete);
        for (const auto* r : c.of(stream::RecordType::GroundTruthPose, c.sensor("groundtruth").id))
            poses.push_back(test::pose_of(*r).pose);
        REQUIRE(poses.size() == std::size_t(test::kCalibratedScans));
        return c;
    };
    std::vector<stream::Pose> poses;
    SUBCASE("body base_link: T_map_base = T_map_os T_os_base") {
        CHECK(convert(poses).info.extra.at("groundtruth_frame") == "base_link");
        // T_os_base = inverse of (R_z(pi/2), (0.1, 0, 0.3)): R_z(-pi/2), t = -R_z(-pi/2) (0.1, 0, 0.3) =
        // (0, 0.1, -0.3); after the unrotated T_map_os at (k, 2, 0): (k, 2.1, -0.3), R_z(-pi/2).
        for (std::size_t k = 0; k < poses.size(); ++k)
            check_pose(poses[k], {double(k), 2.1, -0.3}, {{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}});
    }
    SUBCASE("body os_sensor: the poses as the topic gives them") {
        o.body_frame = "os_sensor";
        CHECK(convert(poses).info.extra.at("groundtruth_frame") == "os_sensor");
        for (std::size_t k = 0; k < poses.size(); ++k)
            check_pose(poses[k], {double(k), 2, 0}, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    }
    SUBCASE("a frame /tf_static does not link: left as given, with a warning") {
        o.topics.pose = "/ground_truth/elsewhere";
        const test::Converted c = convert(poses);
        CHECK(c.info.extra.at("groundtruth_frame") == "elsewhere");
        CHECK(has_warning(c.warnings,
                          "is the pose of frame elsewhere, not linked to the body frame base_link"));
        for (std::size_t k = 0; k < poses.size(); ++k)
            check_pose(poses[k], {double(k), 2, 0}, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    }
}

TEST_CASE("rosbag without CameraInfo or /tf_static: unknown intrinsics, identity extrinsics, warnings") {
    const std::string p = test::temp_dir() + "/plain.bag";
    test::write_sample_bag(p, false);
    datasets::RosbagOptions o;
    o.path = p;
    o.topics = {"/os_cloud_node/points", "/camera/image_raw", "/imu/data", "/ground_truth", ""};
    const test::Converted c = test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); });
    REQUIRE(c.complete);
    CHECK(c.sensor("/camera/image_raw").intrinsics == std::array<double, 4>{0, 0, 0, 0});
    CHECK(c.sensor("/imu/data").T_body_sensor.t == std::array<double, 3>{0, 0, 0});
    CHECK(has_warning(c.warnings, p + ": no /camera/camera_info (CameraInfo); camera intrinsics unknown"));
    // The IMU messages have no frame_id: the body frame is the LiDAR's.
    CHECK(c.info.extra.at("body_frame") == "os_sensor");
    CHECK(has_warning(c.warnings, p + ": no /tf_static; sensor extrinsics identity (body frame os_sensor)"));
}

TEST_CASE("rosbag calibration: bad flags and a CameraInfo of another size, one error line") {
    const std::string bag = calibrated_path();
    const auto fails = [&](const datasets::RosbagOptions& o, const std::string& message) {
        CAPTURE(message);
        CHECK_THROWS_WITH_AS(test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); }),
                             message.c_str(), datasets::DatasetError);
    };
    datasets::RosbagOptions o = options();
    o.topics.camera_info = "/camera/wrong_info";
    fails(o, bag + ": topic /camera/wrong_info is for 8x6 images, /camera/image_raw has 4x3");
    o.topics.camera_info = "/imu/data";
    fails(o, bag + ": topic /imu/data (--camera-info-topic) is sensor_msgs/Imu, not sensor_msgs/CameraInfo");
    o.topics.camera_info = "/nope";
    CHECK_THROWS_WITH_AS(test::convert([&](auto& ctx) { return datasets::convert_rosbag(o, ctx); }),
                         doctest::Contains((bag + ": no topic /nope").c_str()), datasets::DatasetError);
    o = options();
    o.body_frame = "velodyne";
    fails(o, bag + ": --body-frame velodyne is in neither /tf_static nor a sensor's frame_id");
    const auto r = test::sh(test::bin("slam-convert") + " rosbag " + bag +
                            " --lidar-topic /os_cloud_node/points --image-topic /camera/image_raw "
                            "--camera-info-topic /camera/wrong_info -o " +
                            test::temp_dir() + "/wrong.slf");
    CHECK(r.exit_code == 1);
    CHECK(r.err == "slam-convert: error: " + bag +
                       ": topic /camera/wrong_info is for 8x6 images, /camera/image_raw has 4x3\n");
}
