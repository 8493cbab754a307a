// The onset change of each metric, the frame it moved, the prime suspect and the headline, on small
// hand-made series whose expected values are worked out by hand in the comments.
#include "diagnose/diagnose.hpp"

#include <cmath>
#include <doctest/doctest.h>

using namespace slamfuse::diagnose;

namespace {

// Frames 0..19; posed on 0..9 and 16..19 (lost 10..15).
//   brightness: 10, 12, 10, ... on 0..9 (mean 11, std 1), then 5
//   b:          7 on 0..9 (flat), then 4
//   c:          1, 3, ... on 0..9 (mean 2, std 1), 2 on frame 10, then 10
//   d:          0, 2, ... on 0..9 (mean 1, std 1), 9 on 10 and 11, then 1
//   brightness perturbation on 10..19, blur on 3..19, noise on 14..19.
RunData hand_made_run(bool perturbed, bool lost) {
    RunData run;
    for (std::uint64_t f = 0; f < 20; ++f) {
        FrameData d;
        d.frame = f;
        d.stamp_ns = static_cast<std::int64_t>(f) * 100000000;
        const bool odd = f % 2 == 1;
        d.inputs["brightness"] = f < 10 ? (odd ? 12 : 10) : 5;
        d.inputs["b"] = f < 10 ? 7 : 4;
        d.inputs["c"] = f < 10 ? (odd ? 3 : 1) : f == 10 ? 2 : 10;
        d.inputs["d"] = f < 10 ? (odd ? 2 : 0) : f <= 11 ? 9 : 1;
        if (perturbed) {
            d.inputs["perturbed_brightness"] = f >= 10 ? 1 : 0;
            d.inputs["perturbed_blur"] = f >= 3 ? 1 : 0;
            d.inputs["perturbed_noise"] = f >= 14 ? 1 : 0;
            std::string p;
            if (f >= 3) p = "blur(kernel=3)";
            if (f >= 10) p += ";brightness(delta=-50)";
            if (f >= 14) p += ";noise(std=4)";
            d.perturbation = p;
        }
        if (!lost || f < 10 || f > 15) d.est = std::array<double, 3>{0.1 * static_cast<double>(f), 0, 0};
        run.frames.push_back(d);
    }
    return run;
}

Window window_of(const RunData& run) {
    Window w;
    w.first = 5;
    w.last = 19;
    w.frames = {{16, 0, {}, 60}, {10, 0, {}, 50}}; // the onset is the earliest, not the best
    for (const std::string& name : metric_names(run)) {
        MetricChange m;
        m.metric = name;
        w.changes.push_back(m);
    }
    return w;
}

const MetricChange& change(const Window& w, const std::string& name) {
    for (const MetricChange& m : w.changes)
        if (m.metric == name) return m;
    FAIL("no metric " << name);
    return w.changes.front();
}

std::vector<std::string> order(const Window& w) {
    std::vector<std::string> names;
    for (const MetricChange& m : w.changes)
        names.push_back(m.metric);
    return names;
}

} // namespace

TEST_CASE(
    "onset: change in units of the spread before, with a floor for a flat metric, and the frame it moved") {
    const RunData run = hand_made_run(true, true);
    Window w = window_of(run);
    onset_changes(run, w, Config{});
    CHECK(w.onset == 10);
    // brightness: before 0..9 mean 11, std 1; after 10..12 mean 5: z = -6. Run std 3.08 (floor 0.31 < 1).
    const MetricChange& br = change(w, "brightness");
    CHECK(br.onset_before_mean == doctest::Approx(11));
    CHECK(br.onset_after_mean == doctest::Approx(5));
    CHECK(br.onset_spread == doctest::Approx(1));
    CHECK(br.onset_z == doctest::Approx(-6));
    REQUIRE(br.moved);
    CHECK(*br.moved == 0);
    // b: flat 7 before (std 0), 4 after; over the run mean 5.5, std 1.5: spread 0.1 x 1.5, z = -3 / 0.15.
    const MetricChange& b = change(w, "b");
    CHECK(b.onset_spread == doctest::Approx(0.15));
    CHECK(b.onset_z == doctest::Approx(-20));
    CHECK(*b.moved == 0);
    // c: frame 10 unchanged (2), then 10: after mean 22/3, z = (22/3 - 2) / 1; it moved at frame 11.
    const MetricChange& c = change(w, "c");
    CHECK(c.onset_z == doctest::Approx(16.0 / 3));
    REQUIRE(c.moved);
    CHECK(*c.moved == 1);
    // d: up at 10 and 11, back at 12: the same z, but no lasting shift.
    const MetricChange& d = change(w, "d");
    CHECK(d.onset_z == doctest::Approx(16.0 / 3));
    CHECK_FALSE(d.moved);
    // The brightness indicator: 0 before (std 0), 1 after; run std 0.5: spread 0.05, z = 20.
    CHECK(change(w, "perturbed_brightness").onset_z == doctest::Approx(20));
    // Blur on 3..19: before mean 0.7, std sqrt(0.21); after 1: z = 0.3 / 0.458 = 0.655, under 3: not moved.
    CHECK(change(w, "perturbed_blur").onset_z == doctest::Approx(0.3 / std::sqrt(0.21)));
    CHECK_FALSE(change(w, "perturbed_blur").moved);
    CHECK(change(w, "perturbed_noise").onset_z == 0);
}

TEST_CASE("onset: the perturbation that began with the failure is the prime suspect and heads the causes") {
    const RunData run = hand_made_run(true, true);
    Window w = window_of(run);
    onset_changes(run, w, Config{});
    // Blur began at 3 (before the window's first frame 5), noise at 14 (after the onset): not suspects.
    REQUIRE(w.suspects.size() == 1);
    CHECK(w.suspects[0].kind == "brightness");
    CHECK(w.suspects[0].description == "brightness(delta=-50)");
    CHECK(w.suspects[0].first == 10);
    REQUIRE(w.lost_first);
    CHECK(*w.lost_first == 10);
    CHECK(*w.lost_last == 15);
    // Moved at the onset: the suspect's indicator, then what it acts on (brightness, |z| 6) before b (|z|
    // 20); then c, which moved a frame later; then the metrics that did not move, by |onset z|.
    CHECK(order(w) == std::vector<std::string>{"perturbed_brightness", "brightness", "b", "c", "d",
                                               "perturbed_blur", "perturbed_noise"});
    REQUIRE(w.causes.size() == 4);
    CHECK(w.causes[0].kind == "perturbation");
    CHECK(w.causes[0].text == "brightness(delta=-50) began at frame 10");
    CHECK(w.causes[1].text == "brightness fell at frame 10 (onset z -6)");
    CHECK(w.causes[2].text == "b fell at frame 10 (onset z -20)");
    CHECK(w.causes[3].text == "c rose at frame 11 (onset z 5.33)");
    CHECK(w.headline == "frames 10-15 lost: brightness(delta=-50) began at frame 10");
}

TEST_CASE("onset: without a perturbation the largest lasting change at the onset leads") {
    const RunData run = hand_made_run(false, false);
    Window w = window_of(run);
    onset_changes(run, w, Config{});
    CHECK(w.suspects.empty());
    CHECK_FALSE(w.lost_first);
    CHECK(order(w) == std::vector<std::string>{"b", "brightness", "c", "d"});
    CHECK(w.headline == "frame 10: b fell at frame 10 (onset z -20)");
}

TEST_CASE("onset: too few frames before the onset give no onset change") {
    const RunData run = hand_made_run(false, false);
    Window w = window_of(run);
    w.first = 0;
    w.frames = {{2, 0, {}, 50}}; // 2 frames before: fewer than 3
    onset_changes(run, w, Config{});
    CHECK(std::isnan(change(w, "brightness").onset_z));
    CHECK_FALSE(change(w, "brightness").moved);
    CHECK(w.headline == "frame 2: no input metric moved at the onset");
}

TEST_CASE("onset: the quantity each perturbation kind acts on") {
    CHECK(metric_acted_on("brightness") == "brightness");
    CHECK(metric_acted_on("contrast") == "contrast");
    CHECK(metric_acted_on("blur") == "sharpness");
    CHECK(metric_acted_on("dropout").empty());
}

TEST_CASE("windows: a failure's window spans its lost frames until tracking is back") {
    // hand_made_run: lost on 10..15 (no pose), posed again from 16. Frames of interest: the loss at 10
    // (score 50) and the recovery at 16 (score 10), 2 frames either side.
    const RunData run = hand_made_run(true, true);
    Config c;
    c.window = 2;
    const std::vector<FrameOfInterest> frames{{10, 0, {}, 50}, {16, 0, {}, 10}};
    REQUIRE(lost_runs(run) == std::vector<std::pair<std::uint64_t, std::uint64_t>>{{10, 15}});
    // 10 is lost: [10 - 2, 15 + 2] = [8, 17]; 16 is not: [14, 18]; they overlap: one window [8, 18]
    // (without the lost run they would be [8, 12] and [14, 18], and frame 13 would be baseline).
    const std::vector<Window> windows = make_windows(run, frames, c);
    REQUIRE(windows.size() == 1);
    const Window& w = windows[0];
    CHECK(w.first == 8);
    CHECK(w.last == 18);
    CHECK(w.onset == 10);
    CHECK(*w.lost_first == 10);
    CHECK(*w.lost_last == 15);
    // b: 7 on 0..9, 4 on 10..19. Baseline = the frames outside [8, 18]: 0..7 and 19, (8 x 7 + 4) / 9;
    // during = 8..18: (2 x 7 + 9 x 4) / 11; before = the 2 frames before the window, 6 and 7: 7.
    const MetricChange& b = change(w, "b");
    CHECK(b.baseline_mean == doctest::Approx(60.0 / 9));
    CHECK(b.during_mean == doctest::Approx(50.0 / 11));
    CHECK(b.before_mean == doctest::Approx(7));
    // The loss alone: its window still reaches 2 frames past the last lost frame.
    const std::vector<Window> alone = make_windows(run, {{10, 0, {}, 50}}, c);
    REQUIRE(alone.size() == 1);
    CHECK(alone[0].first == 8);
    CHECK(alone[0].last == 17);
    // A frame of interest that is not lost keeps [f - 2, f + 2].
    const std::vector<Window> posed = make_windows(run, {{16, 0, {}, 10}}, c);
    REQUIRE(posed.size() == 1);
    CHECK(posed[0].first == 14);
    CHECK(posed[0].last == 18);
}

TEST_CASE("windows: lost to the end of the run, and several lost runs") {
    RunData run;
    // Posed 0..4, lost 5..6, posed 7..11, lost 12..14 (the end).
    for (std::uint64_t f = 0; f < 15; ++f) {
        FrameData d;
        d.frame = f;
        d.inputs["x"] = static_cast<double>(f);
        if (f < 5 || (f >= 7 && f < 12)) d.est = std::array<double, 3>{0, 0, 0};
        run.frames.push_back(d);
    }
    CHECK(lost_runs(run) == std::vector<std::pair<std::uint64_t, std::uint64_t>>{{5, 6}, {12, 14}});
    Config c;
    c.window = 1;
    // 5 -> [4, 7]; 12 -> [11, 14] (clamped to the last frame): apart (7 + 1 < 11).
    const std::vector<Window> windows = make_windows(run, {{5, 0, {}, 50}, {12, 0, {}, 60}}, c);
    REQUIRE(windows.size() == 2);
    CHECK(windows[0].first == 11); // ranked by score
    CHECK(windows[0].last == 14);
    CHECK(*windows[0].lost_first == 12);
    CHECK(*windows[0].lost_last == 14);
    CHECK(windows[1].first == 4);
    CHECK(windows[1].last == 7);
    CHECK(*windows[1].lost_last == 6);
}
