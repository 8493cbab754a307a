// orb end to end: slam-convert | slam-run orb | slam-eval on the real slices (TUM fr3/teddy RGB-D, EuRoC
// V1_01 stereo at rest, KITTI odometry 03 stereo) and on synthetic RGB-D and stereo sequences, each against
// the dataset's own ground truth, with the accuracy targets of issue 7.
#include "helpers.hpp"
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>

using namespace slamfuse;
using namespace slamfuse::test;
using namespace slamfuse::test::orb;

namespace {

std::string teddy() {
    return "tum '" + data_dir("tum/rgbd_dataset_freiburg3_teddy") + "'";
}
std::string euroc() {
    const std::string dir = data_dir("euroc/V1_01_easy");
    return "euroc '" + dir + "' --groundtruth '" + dir +
           "/mav0/state_groundtruth_estimate0/groundtruth_tum.txt'";
}

int count(const RunOutput& run, stream::EventKind kind) {
    int n = 0;
    for (const auto& [frame, kinds] : run.events)
        for (auto k : kinds)
            n += k == kind;
    return n;
}

} // namespace

TEST_CASE("orb rgbd: TUM fr3/teddy within 5 cm ATE after SE(3) alignment") {
    const std::string out = run_orb(converted(teddy()));
    const RunOutput run = read_run_output(out);
    CHECK(run.complete);
    CHECK(run.poses.size() == 157); // every RGB-D pair of the slice tracked
    CHECK(count(run, stream::EventKind::TrackingLost) == 0);
    CHECK(count(run, stream::EventKind::Keyframe) >= 3);
    const nlohmann::json j = evaluate(out);
    MESSAGE("orb rgbd teddy: ATE " << ate(j) << " m over " << j["pairs"] << " pairs");
    CHECK(ate(j) < 0.05);
    // The camera moves about 1.9 m in the slice: the estimate must move too (not a frozen pose).
    const auto &first = run.poses.begin()->second.t, last = run.poses.rbegin()->second.t;
    CHECK(std::hypot(last[0] - first[0], last[1] - first[1], last[2] - first[2]) > 0.3);
}

TEST_CASE("orb stereo: EuRoC V1_01 at rest stays within 2 cm") {
    const std::string out = run_orb(converted(euroc()));
    const RunOutput run = read_run_output(out);
    CHECK(run.poses.size() == 30);
    // The world is the first frame's body: a drone at rest has every estimate at the origin.
    double worst = 0;
    for (const auto& [frame, pose] : run.poses)
        worst = std::max(worst, std::hypot(pose.t[0], pose.t[1], pose.t[2]));
    MESSAGE("orb stereo V1_01: largest distance from the start " << worst << " m");
    CHECK(worst < 0.02);
    CHECK(ate(evaluate(out)) < 0.02);
}

TEST_CASE("orb stereo: KITTI odometry 03 smoke run") {
    const std::string out =
        run_orb(converted("kitti '" + data_dir("kitti/odometry/dataset/sequences/03") + "' 2>/dev/null"));
    const RunOutput run = read_run_output(out);
    CHECK(run.poses.size() == 5);
    // poses/03.txt: 3.85 m forward in 5 frames.
    const auto& last = run.poses.rbegin()->second.t;
    CHECK(std::hypot(last[0], last[1], last[2]) == doctest::Approx(3.85).epsilon(0.05));
    CHECK(ate(evaluate(out)) < 0.05);
}

TEST_CASE("orb rgbd and stereo: a synthetic loop against its exact ground truth") {
    // 100 frames at 20 Hz and 2 m/s: 10 m of a loop of radius 30 m (a turn of 19 degrees).
    const std::string& in =
        converted("synthetic --sensors rgbd,stereo --frames 100 --trajectory loop --speed 2 --rate 20");
    for (const std::string mode : {"rgbd", "stereo"}) {
        CAPTURE(mode);
        const std::string out = run_orb(in, "--param mode=" + mode);
        const RunOutput run = read_run_output(out);
        CHECK(run.poses.size() == 100);
        CHECK(count(run, stream::EventKind::TrackingLost) == 0);
        const nlohmann::json j = evaluate(out);
        MESSAGE("orb " << mode << " synthetic 10 m: ATE " << ate(j) << " m");
        CHECK(ate(j) < 0.07); // under 0.7% of the path
        // Unaligned, the estimate's world is the first body frame, as the ground truth's is after
        // `origin` alignment: every point within 1.5% of the 10 m travelled.
        CHECK(evaluate(out, "--align origin")["ape"]["trans"]["max"].get<double>() < 0.15);
    }
}

/// Teddy (camera and depth) without its first `frames` frames: a run that starts later in the sequence.
static std::string teddy_from(int frames) {
    return fuzz_stream(converted(teddy()),
                       R"({"rules": [{"kinds": ["camera", "depth"], "frames": {"ranges": [[0, )" +
                           std::to_string(frames - 1) + R"(]]}, "perturb": [{"kind": "drop"}]}]})",
                       temp_dir() + "/teddy_from" + std::to_string(frames));
}

TEST_CASE("orb mono: teddy up to scale (Sim(3)), never the mirrored motion, and a drone at rest never "
          "initialises") {
    const std::string out = run_orb(converted(teddy()), "--param mode=mono");
    const RunOutput run = read_run_output(out);
    CHECK(count(run, stream::EventKind::Initialised) == 1);
    CHECK(run.poses.size() >= 140); // initialised within the first frames
    const nlohmann::json j = evaluate(out, "--align sim3");
    MESSAGE("orb mono teddy: ATE (sim3) " << ate(j) << " m, scale " << j["alignment"]["scale"]);
    // ORB-SLAM2's final trajectory on this slice: 0.0080-0.0111 m in 3 runs (docs/orb-vs-orb-slam2.md).
    // A two-view initialisation on the mirrored motion (the bas-relief ambiguity; init_parallax_deg=1 gave
    // it) cannot be aligned away: 0.12 m, and rotations about 177 degrees off after the alignment.
    // Triangulating against the previous keyframe alone (mono_triangulate_keyframes=1) gives 0.016 m.
    CHECK(ate(j) < 0.012);
    CHECK(j["ape"]["rot_deg"]["max"].get<double>() < 10);
    // Started at frame 60, where 1 degree of parallax also initialised mirrored.
    const std::string later = run_orb(teddy_from(60), "--param mode=mono");
    const nlohmann::json jl = evaluate(later, "--align sim3");
    MESSAGE("orb mono teddy from frame 60: ATE (sim3) " << ate(jl) << " m");
    CHECK(ate(jl) < 0.02);
    CHECK(jl["ape"]["rot_deg"]["max"].get<double>() < 10);
    // Forward motion (the synthetic loop, 0.1 m a frame): its parallax grows slowly, none at the focus of
    // expansion; the forward baseline needs 1 degree, not 3 (3 would wait until frame 84 of 100).
    const std::string forward = run_orb(
        converted("synthetic --sensors rgbd --frames 100 --trajectory loop --speed 2 --rate 20 --seed 3"),
        "--param mode=mono");
    const nlohmann::json jf = evaluate(forward, "--align sim3");
    MESSAGE("orb mono synthetic loop, forward: ATE (sim3) " << ate(jf) << " m, " << jf["pairs"] << " poses");
    CHECK(jf["pairs"].get<int>() >= 90);
    CHECK(ate(jf) < 0.2); // 2 % of the 10 m path
    // V1_01's frames come from a drone on the ground: no parallax, so no two-view initialisation.
    const RunOutput rest = read_run_output(run_orb(converted(euroc()), "--param mode=mono"));
    CHECK(rest.poses.empty());
    CHECK(rest.complete);
}

TEST_CASE("orb rgbd: points up to 30 m at 0.2 m a frame, no frame lost") {
    // 80 frames at 20 Hz and 4 m/s: 16 m of the 30 m radius loop, the ground and objects up to 30 m deep.
    // OpenCV's PnP RANSAC returns the EPnP solution over all its inliers, which over such a depth range
    // can be far off (it once left 0-9 of about 380 inliers, and single frames were lost); the refinement
    // from the predicted pose keeps every frame.
    const std::string& in =
        converted("synthetic --sensors rgbd --frames 80 --trajectory loop --speed 4 --rate 20");
    const std::string out = run_orb(in, "--param mode=rgbd --param max_depth=30");
    const RunOutput run = read_run_output(out);
    CHECK(run.poses.size() == 80);
    CHECK(count(run, stream::EventKind::TrackingLost) == 0);
    const nlohmann::json j = evaluate(out);
    MESSAGE("orb rgbd synthetic 16 m, points up to 30 m: ATE " << ate(j) << " m");
    CHECK(ate(j) < 0.08); // under 0.5% of the path
}
