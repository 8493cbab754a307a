// orb relocalises after a dark window (issue 22): TUM fr3/teddy with frames 60-89 darkened by -250
// (slam-fuzz native config), in RGB-D mode. No feature survives the darkness, so tracking is lost at
// frame 60; from frame 90 on the images are the dataset's own again, and orb must find its map again by
// place recognition and pose every frame to the end, as accurately as it tracks the undarkened slice.
#include "helpers.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>
#include <fstream>
#include <map>
#include <sstream>

using namespace slamfuse;
using namespace slamfuse::test;
using namespace slamfuse::test::orb;

namespace {

/// Frames of `run` with an event of `kind`.
std::vector<std::uint64_t> frames_with(const RunOutput& run, stream::EventKind kind) {
    std::vector<std::uint64_t> out;
    for (const auto& [frame, kinds] : run.events)
        for (auto k : kinds)
            if (k == kind) out.push_back(frame);
    return out;
}

/// frame -> APE (metres) from slam-eval's --per-frame CSV (columns time,frame,ape,...).
std::map<std::uint64_t, double> per_frame_ape(const std::string& csv) {
    std::ifstream in(csv);
    std::map<std::uint64_t, double> ape;
    std::string line;
    std::getline(in, line);
    REQUIRE(line.rfind("time,frame,ape,", 0) == 0);
    while (std::getline(in, line)) {
        std::istringstream cells(line);
        std::string time, frame, value;
        std::getline(cells, time, ',');
        std::getline(cells, frame, ',');
        std::getline(cells, value, ',');
        if (!value.empty()) ape[std::stoull(frame)] = std::stod(value);
    }
    return ape;
}

/// `clean` with its camera frames [first, last] darkened by `delta` (slam-fuzz's native config), through
/// orb in RGB-D mode, in `dir`; the path of slam-run's output.
std::string run_darkened(const std::string& dir, const std::string& clean, int first, int last, int delta) {
    const std::string dark = fuzz_stream(
        clean,
        R"({"schema": "slamfuse.fuzz/1", "rules": [{"kinds": ["camera"], "frames": {"ranges": [[)" +
            std::to_string(first) + ", " + std::to_string(last) +
            R"(]]}, "perturb": [{"kind": "brightness", "delta": )" + std::to_string(delta) + "}]}]}",
        dir + "/dark");
    return run_orb(dark, "--param mode=rgbd");
}

/// A complete run with one tracking-lost event, at `lost_at`, and one relocalised event within the
/// first three frames from `light_again` (the first undarkened frame): the relocalised frame.
std::uint64_t lost_once_then_relocalised(const RunOutput& run, std::uint64_t lost_at,
                                         std::uint64_t light_again) {
    CHECK(run.complete);
    const auto lost = frames_with(run, stream::EventKind::TrackingLost);
    const auto relocalised = frames_with(run, stream::EventKind::Relocalised);
    REQUIRE(lost.size() == 1);
    CHECK(lost[0] == lost_at);
    REQUIRE(relocalised.size() == 1);
    CHECK(relocalised[0] >= light_again);
    CHECK(relocalised[0] <= light_again + 2);
    return relocalised[0];
}

} // namespace

TEST_CASE("orb rgbd: teddy darkened over frames 60-89 is lost at 60 and relocalised from 90 on") {
    const std::string dir = temp_dir();
    const std::string& clean = converted("tum '" + data_dir("tum/rgbd_dataset_freiburg3_teddy") + "'");
    const std::string out = run_darkened(dir, clean, 60, 89, -250);
    const RunOutput run = read_run_output(out);

    // Lost once, at the first dark frame; relocalised once, within the first frames after the darkness.
    const std::uint64_t back = lost_once_then_relocalised(run, 60, 90);
    // Poses: frames 0-59 and, after the darkness, every one of frames back..156.
    int before = 0, dark = 0, after = 0;
    for (const auto& [frame, pose] : run.poses)
        (frame < 60 ? before : frame < 90 ? dark : after) += 1;
    CHECK(before == 60);
    CHECK(dark == 0);
    CHECK(after == static_cast<int>(157 - back));

    // Accuracy against the TUM ground truth, SE(3) alignment over every posed frame. Undarkened, orb
    // tracks the slice at 5.7 mm ATE with a largest APE of 12.6 mm (measured before relocalisation was
    // changed, and unchanged by it); a relocalised trajectory must stay within twice those: the map
    // is found again, not a new one started (a restart from the identity would be off by the 0.3 m the
    // camera moved in the dark).
    const nlohmann::json j = evaluate(out, "--per-frame '" + dir + "/dark.csv'");
    CHECK(ate(j) < 0.0114);
    MESSAGE("orb rgbd teddy, dark 60-89: ATE " << ate(j) << " m over " << j["pairs"] << " pairs");
    const auto ape = per_frame_ape(dir + "/dark.csv");
    double worst_after = 0;
    int evaluated_after = 0;
    for (const auto& [frame, e] : ape)
        if (frame >= 90) worst_after = std::max(worst_after, e), ++evaluated_after;
    MESSAGE("largest APE after the darkness: " << worst_after << " m over " << evaluated_after << " frames");
    CHECK(evaluated_after == after);
    CHECK(worst_after < 0.0252);
}

TEST_CASE(
    "orb rgbd: a synthetic loop darkened before it closes relocalises against the keyframes of its start") {
    // The generator's loop of radius R = 2 m at v = 1 m/s and 20 frames/s: 0.05 m a frame, phase
    // phi = v t / R = 0.025 rad a frame, a lap in 2 pi / 0.025 = 251.3 frames. Frames 200-250 black (2.5 m
    // in the dark); from frame 251 the camera is back at the start of the loop, where the map began.
    const std::string& clean =
        converted("synthetic --sensors rgbd --frames 280 --trajectory loop --size 2 --speed 1 --rate 20");
    const std::string dir = temp_dir();
    const std::string out = run_darkened(dir, clean, 200, 250, -255);
    const RunOutput run = read_run_output(out);

    // One lost and one relocalised event: the pair, and nothing lost again after it.
    const std::uint64_t back = lost_once_then_relocalised(run, 200, 251);
    for (std::uint64_t f = 0; f < 280; ++f) {
        CAPTURE(f);
        CHECK(run.poses.count(f) == (f < 200 || f >= back ? 1u : 0u));
    }

    // The place found: the keyframe the relocalised event names ("against keyframe K ..."), made at the
    // frame of its "keyframe K: ..." event; on the circle, frames a and b lie 2 R sin(0.025 |a - b| / 2)
    // apart (modulo the lap). It must be one of the keyframes of the loop's start, not of where the
    // camera was lost (2.5 m back).
    std::string message;
    for (std::size_t i = 0; i < run.events.at(back).size(); ++i)
        if (run.events.at(back)[i] == stream::EventKind::Relocalised) message = run.messages.at(back)[i];
    INFO(message);
    REQUIRE(message.rfind("against keyframe ", 0) == 0);
    const std::string keyframe = message.substr(17, message.find(' ', 17) - 17);
    long keyframe_frame = -1;
    for (const auto& [frame, texts] : run.messages)
        for (const std::string& text : texts)
            if (text.rfind("keyframe " + keyframe + ":", 0) == 0) keyframe_frame = static_cast<long>(frame);
    REQUIRE(keyframe_frame >= 0);
    const double apart =
        2 * 2.0 *
        std::abs(std::sin(0.025 * static_cast<double>(static_cast<long>(back) - keyframe_frame) / 2));
    MESSAGE("relocalised at frame " << back << " against keyframe " << keyframe << " (frame "
                                    << keyframe_frame << "), " << apart << " m away by the trajectory");
    CHECK(apart < 0.25);

    // Accuracy against the exact ground truth with the first poses made to coincide (--align origin: the
    // APE of a frame is its drift since the start). Undarkened, orb has drifted 0.12 m by frames 251-279,
    // a lap's drift; relocalised onto the start's map it must carry at most half of that there (measured:
    // 0.050 m, against 0.032 m over frames 0-20, the map it found again).
    const std::string clean_out = run_orb(clean, "--param mode=rgbd");
    evaluate(out, "--align origin --per-frame '" + dir + "/dark.csv'");
    evaluate(clean_out, "--align origin --per-frame '" + dir + "/clean.csv'");
    const auto worst = [](const std::map<std::uint64_t, double>& ape, std::uint64_t from, std::uint64_t to) {
        double w = 0;
        for (const auto& [frame, e] : ape)
            if (frame >= from && frame <= to) w = std::max(w, e);
        return w;
    };
    const auto dark_ape = per_frame_ape(dir + "/dark.csv"), clean_ape = per_frame_ape(dir + "/clean.csv");
    const double after = worst(dark_ape, back, 279), clean_after = worst(clean_ape, back, 279);
    MESSAGE("largest APE after relocalisation " << after << " m; undarkened " << clean_after << " m");
    CHECK(clean_after > 0.08); // the lap's drift is there to be removed
    CHECK(after < 0.5 * clean_after);
}
