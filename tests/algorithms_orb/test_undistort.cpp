// orb's undistortion of a radtan camera (camera.cpp, through lib/algorithms/camera/undistortion.cpp): the
// remap that make_mono_rig builds reads each undistorted pixel from where the distortion formula (radtan.hpp,
// written out from its definition) puts it in the raw image.
#include "radtan.hpp"

#include "algorithms/camera/orb/camera.hpp"

#include <opencv2/imgproc.hpp>

using slamfuse::test::Radtan;

TEST_CASE("orb undistorts a radtan camera as the distortion formula says") {
    const Radtan d;
    // By hand at (620, 240): x = 0.6, y = 0, r^2 = 0.36, radial = 1 - 0.108 + 0.01296 + 0.00046656 =
    // 0.90542656; x_d = 0.6 radial + p2 (0.36 + 0.72) = 0.541095936, y_d = p1 0.36 = 0.00036:
    // u_d = 500 x_d + 320 = 590.547968, v_d = 480 y_d + 240 = 240.1728.
    CHECK(d.distort(620, 240)[0] == doctest::Approx(590.547968).epsilon(1e-9));
    CHECK(d.distort(620, 240)[1] == doctest::Approx(240.1728).epsilon(1e-9));
    const slamfuse::algorithms::orb::MonoRig rig = slamfuse::algorithms::orb::make_mono_rig(d.camera());
    CHECK(rig.camera.fx == 500); // the undistorted image keeps K
    CHECK(rig.camera.cy == 240);
    slamfuse::test::check_undistortion(
        d, [&](const cv::Mat& raw) { return rig.undistort.apply(raw, cv::INTER_LINEAR); }, 0.05);
}

TEST_CASE("orb leaves an undistorted camera alone") {
    const Radtan d;
    slamfuse::stream::SensorInfo none = d.camera();
    none.distortion_model = "none";
    CHECK(slamfuse::algorithms::orb::make_mono_rig(none).undistort.map1.empty());
    none.distortion_model = "radtan";
    none.distortion = {0, 0, 0, 0};
    CHECK(slamfuse::algorithms::orb::make_mono_rig(none).undistort.map1.empty());
    none.distortion_model = "equidistant";
    CHECK(slamfuse::algorithms::orb::make_mono_rig(none).undistort.map1.empty());
    none.distortion_model = "division";
    CHECK_THROWS_WITH_AS(slamfuse::algorithms::orb::make_mono_rig(none),
                         doctest::Contains("unknown distortion model 'division'"), std::invalid_argument);
}

TEST_CASE("orb undistorts an equidistant (fisheye) camera") {
    slamfuse::stream::SensorInfo fisheye = Radtan().camera();
    fisheye.distortion_model = "equidistant";
    fisheye.distortion = {-0.013, 0.021, -0.017, 0.005};
    CHECK_FALSE(slamfuse::algorithms::orb::make_mono_rig(fisheye).undistort.map1.empty());
}
