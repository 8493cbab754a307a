// The RGB-D front end's undistortion (lib/algorithms/camera/, shared by rgbd-odometry and kinfu): its remap
// tables read each undistorted pixel from where the distortion formula (tests/algorithms_orb/radtan.hpp,
// written out from its definition) puts it in the raw image.
#include "radtan.hpp"

#include "algorithms/camera/rgbd_frames.hpp"

#include <opencv2/imgproc.hpp>

using namespace slamfuse;
using slamfuse::test::Radtan;

namespace {

std::map<std::uint16_t, stream::SensorInfo> rgbd_sensors(const stream::SensorInfo& camera) {
    stream::SensorInfo depth = camera;
    depth.id = 2;
    depth.kind = stream::SensorKind::Depth;
    depth.name = "depth";
    depth.format = stream::PixelFormat::Depth16;
    depth.depth_scale = 1000;
    depth.members = {camera.id};
    return {{camera.id, camera}, {depth.id, depth}};
}

} // namespace

TEST_CASE("the RGB-D front end undistorts a radtan camera as the distortion formula says") {
    const Radtan d;
    const algorithms::camera::RgbdCamera c = algorithms::camera::describe_rgbd(rgbd_sensors(d.camera()));
    REQUIRE_FALSE(c.undistort.map1.empty());
    CHECK(c.fx == 500);
    test::check_undistortion(
        d, [&](const cv::Mat& raw) { return c.undistort.apply(raw, cv::INTER_LINEAR); },
        0.05); // remap interpolates at 1/32 pixel even with float maps
}

TEST_CASE("the RGB-D front end refuses unusable distortion descriptions") {
    stream::SensorInfo cam = Radtan().camera();
    cam.distortion = {0.1, 0.01, 0.001};
    CHECK_THROWS_WITH_AS(algorithms::camera::describe_rgbd(rgbd_sensors(cam)),
                         doctest::Contains("radtan distortion needs 4 or 5 coefficients"),
                         std::invalid_argument);
    cam.distortion_model = "division";
    CHECK_THROWS_WITH_AS(algorithms::camera::describe_rgbd(rgbd_sensors(cam)),
                         doctest::Contains("unknown distortion model 'division'"), std::invalid_argument);
    cam.distortion_model = "none";
    CHECK(algorithms::camera::describe_rgbd(rgbd_sensors(cam)).undistort.map1.empty());
}
