// orb on bad input: black, saturated and textureless images, missing depth, and unusable or wrong camera
// descriptions. Damaged frames are reported lost (never a crash), the run carries on and relocalises;
// an unusable description is one error.
#include "helpers.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

using namespace slamfuse;
using namespace slamfuse::test;
using namespace slamfuse::test::orb;

namespace {

/// The first 45 RGB-D pairs of fr3/teddy.
const std::string& teddy45() {
    static const std::string path = [] {
        const std::string p = temp_dir() + "/teddy45.slam";
        const Run r = sh(bin("slam-convert") + " tum '" + data_dir("tum/rgbd_dataset_freiburg3_teddy") +
                         "' 2>/dev/null | " + bin("slam-fuzz") + " -c '" + SLAMFUSE_SOURCE_DIR +
                         "/tests/algorithms_orb/keep45.json' > '" + p + "'");
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        return p;
    }();
    return path;
}

/// `in` (teddy45 by default) through slam-fuzz with one rule on frames 20-29.
std::string fuzzed(const std::string& name, const std::string& kinds, const std::string& perturb,
                   const std::string& in = teddy45()) {
    return fuzz_stream(in,
                       R"({"rules": [{"kinds": [")" + kinds +
                           R"("], "frames": {"ranges": [[20, 29]]}, "perturb": [)" + perturb + "]}]}",
                       temp_dir() + "/" + name);
}

bool has(const RunOutput& run, std::uint64_t frame, stream::EventKind kind) {
    const auto it = run.events.find(frame);
    return it != run.events.end() &&
           std::find(it->second.begin(), it->second.end(), kind) != it->second.end();
}

/// Frames 20-29 damaged: no pose there, lost at `lost_at`, relocalised within 3 frames after, tracked again.
void check_lost_and_back(const RunOutput& run, std::uint64_t lost_at) {
    CHECK(run.complete);
    for (std::uint64_t f = 20; f <= 29; ++f) {
        CAPTURE(f);
        CHECK_FALSE(run.poses.count(f));
    }
    CHECK(has(run, lost_at, stream::EventKind::TrackingLost));
    bool back = false;
    for (std::uint64_t f = 30; f <= 32; ++f)
        back = back || has(run, f, stream::EventKind::Relocalised);
    CHECK(back);
    CHECK(run.poses.size() >= 45 - 10 - 2);
    for (std::uint64_t f = 33; f < 45; ++f) {
        CAPTURE(f);
        CHECK(run.poses.count(f));
    }
}

} // namespace

TEST_CASE("orb: black, saturated and textureless frames are lost, then relocalised") {
    for (const auto& [name, perturb] : {std::pair{"black", R"({"kind": "brightness", "delta": -255})"},
                                        std::pair{"saturated", R"({"kind": "brightness", "delta": 255})"},
                                        std::pair{"textureless", R"({"kind": "contrast", "c": -255})"}}) {
        CAPTURE(name);
        const RunOutput run = read_run_output(run_orb(fuzzed(name, "camera", perturb)));
        check_lost_and_back(run, 20);
    }
}

TEST_CASE("orb stereo and mono: black frames are lost, never a crash") {
    // Stereo: 45 frames of a synthetic stereo loop (2.25 m at 1 m/s), both cameras black in frames 20-29.
    const std::string& stereo = converted("synthetic --sensors stereo --frames 45 --speed 1 --rate 20");
    const std::string black = R"({"kind": "brightness", "delta": -255})";
    check_lost_and_back(read_run_output(run_orb(fuzzed("stereo_black", "camera", black, stereo))), 20);
    // Mono on teddy: initialised before frame 20 (two views with parallax), lost at the black frames.
    const RunOutput mono =
        read_run_output(run_orb(fuzzed("mono_black", "camera", black), "--param mode=mono"));
    CHECK(mono.complete);
    CHECK(has(mono, 20, stream::EventKind::TrackingLost));
    for (std::uint64_t f = 20; f <= 29; ++f) {
        CAPTURE(f);
        CHECK_FALSE(mono.poses.count(f));
    }
}

TEST_CASE("orb: frames without depth are lost, then relocalised") {
    SUBCASE("depth all zero") {
        const RunOutput run = read_run_output(
            run_orb(fuzzed("nodepth", "depth", R"({"kind": "depth_range", "min_m": 0, "max_m": 0.001})")));
        check_lost_and_back(run, 20);
    }
    SUBCASE("depth records missing") {
        // Frame 20 is known to be incomplete when frame 21's image arrives.
        const RunOutput run = read_run_output(run_orb(fuzzed("dropdepth", "depth", R"({"kind": "drop"})")));
        check_lost_and_back(run, 21);
    }
}

TEST_CASE("orb: an unusable camera description is one error and a wrong one still runs") {
    const auto refused = [](const std::string& name, const std::function<void(stream::SensorInfo&)>& edit) {
        const std::string edited = temp_dir() + "/" + name + ".slam";
        rewrite_sensors(teddy45(), edited, edit);
        return sh(bin("slam-run") + " orb < '" + edited + "' > /dev/null");
    };
    const auto rgb = [](stream::SensorInfo& s, const std::function<void(stream::SensorInfo&)>& f) {
        if (s.kind == stream::SensorKind::Camera) f(s);
    };
    const Run fisheye =
        refused("fisheye", [&](auto& s) { rgb(s, [](auto& c) { c.camera_model = "omni"; }); });
    CHECK(fisheye.exit_code == 4);
    CHECK(fisheye.err.find("camera model 'omni' is not supported") != std::string::npos);
    const Run zero_f = refused("zerof", [&](auto& s) { rgb(s, [](auto& c) { c.intrinsics[0] = 0; }); });
    CHECK(zero_f.exit_code == 4);
    CHECK(zero_f.err.find("focal lengths must be positive") != std::string::npos);
    // A wrong but usable description (focal lengths doubled): it runs to the end, no crash.
    const std::string doubled = temp_dir() + "/doubled.slam";
    rewrite_sensors(teddy45(), doubled,
                    [&](auto& s) { rgb(s, [](auto& c) { c.intrinsics[0] *= 2, c.intrinsics[1] *= 2; }); });
    CHECK(read_run_output(run_orb(doubled)).complete);
}

TEST_CASE("orb: a bad parameter is a usage error (exit 2) and a mode without its sensors is one error") {
    const std::string& kitti =
        converted("kitti '" + data_dir("kitti/odometry/dataset/sequences/03") + "' 2>/dev/null");
    for (const char* param : {"mode=lidar", "features=5", "ransac_px=-1", "scale_factor=1"}) {
        CAPTURE(param);
        CHECK(sh(bin("slam-run") + " orb --param " + param + " < '" + kitti + "' > /dev/null").exit_code ==
              2);
    }
    const Run rgbd = sh(bin("slam-run") + " orb --param mode=rgbd < '" + kitti + "' > /dev/null");
    CHECK(rgbd.exit_code == 4);
    CHECK(rgbd.err.find("mode=rgbd needs a depth sensor") != std::string::npos);
}
