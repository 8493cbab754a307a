// The headline numbers of a run (report.html's first table, diagnosis.json's `numbers`).
#include "support_diag.hpp"

#include "diagnose/run_numbers.hpp"
#include "enriched_stream.hpp"

#include <cmath>
#include <doctest/doctest.h>

using namespace slamfuse;
using namespace slamfuse::test;

namespace {

diagnose::FrameData frame(std::uint64_t id, double ape, double rpe, double ms) {
    diagnose::FrameData f;
    f.frame = id;
    f.ape = ape;
    f.rpe = rpe;
    f.compute_ms = ms;
    return f;
}

} // namespace

TEST_CASE("run numbers: RMSE of the per-frame errors, fps of the compute times, memory, lost events") {
    diagnose::RunData run;
    run.frames = {frame(0, 3, diagnose::kNaN, 10), frame(1, 4, 2, 30),
                  frame(2, diagnose::kNaN, diagnose::kNaN, diagnose::kNaN)};
    run.events = {{1, 0, "tracking-lost", ""}, {2, 0, "relocalised", ""}, {2, 0, "tracking-lost", ""}};
    run.peak_rss_mb = 42.5;
    const diagnose::RunNumbers n = diagnose::run_numbers(run);
    CHECK(n.frames == 3);
    CHECK(n.ape_frames == 2);
    CHECK(n.ape_rmse_m == doctest::Approx(std::sqrt((9.0 + 16.0) / 2)));
    CHECK(n.rpe_frames == 1);
    CHECK(n.rpe_rmse_m == doctest::Approx(2));
    CHECK(n.timing.mean_ms == doctest::Approx(20));
    CHECK(n.timing.fps == doctest::Approx(2 / 0.040)); // 2 frames in 40 ms
    REQUIRE(n.peak_rss_mb);
    CHECK(*n.peak_rss_mb == 42.5);
    CHECK(n.lost_events == 2);
    CHECK_FALSE(n.kitti); // no poses
    CHECK(std::isnan(n.path_m));
}

TEST_CASE("run numbers: KITTI's segment errors once the path reaches 100 m") {
    // 151 frames 1 m apart along x; the estimate is 1 % too long. For L = 100 m the devkit's last frame of
    // the segment from f is the first l with d_l > d_f + 100, l = f + 101: segments start at f = 0, 10, ...,
    // 40 (f + 101 <= 150); each estimate's relative motion is 1.01 x 101 m against 101 m, so
    // t_err = 1.01 m / 100 m = 1.01 %, no rotation error; there is no 200 m segment.
    diagnose::RunData run;
    for (std::uint64_t i = 0; i <= 150; ++i) {
        diagnose::FrameData f = frame(i, diagnose::kNaN, diagnose::kNaN, diagnose::kNaN);
        f.gt = {static_cast<double>(i), 0, 0};
        f.est = {1.01 * static_cast<double>(i), 0, 0};
        f.gt_q = f.est_q = {0, 0, 0, 1};
        run.frames.push_back(f);
    }
    const diagnose::RunNumbers n = diagnose::run_numbers(run);
    CHECK(n.path_m == doctest::Approx(150));
    REQUIRE(n.kitti);
    CHECK(n.kitti->segments == 5);
    CHECK(n.kitti->t_err_pct == doctest::Approx(1.01));
    CHECK(n.kitti->r_err_deg_per_100m == doctest::Approx(0).epsilon(1e-9));

    run.frames.resize(100); // 99 m: too short for KITTI's shortest length
    CHECK_FALSE(diagnose::run_numbers(run).kitti);
}

TEST_CASE("run numbers: slam-diagnose writes them in diagnosis.json and opens report.html with them") {
    const InjectedFailure spec;
    const Diagnosed d(spec);
    REQUIRE(d.run.exit_code == 0);
    double sum_ape = 0, sum_rpe = 0, sum_ms = 0;
    std::size_t n_ape = 0, n_rpe = 0;
    for (const KnownFrame& k : known_frames(spec)) {
        sum_ape += k.ape * k.ape, ++n_ape;
        if (std::isfinite(k.rpe)) sum_rpe += k.rpe * k.rpe, ++n_rpe;
        sum_ms += k.compute_ms;
    }
    const auto& n = d.json["numbers"];
    CHECK(n["ape_frames"] == n_ape);
    CHECK(n["ape_rmse_m"].get<double>() == doctest::Approx(std::sqrt(sum_ape / static_cast<double>(n_ape))));
    CHECK(n["rpe_frames"] == n_rpe);
    CHECK(n["rpe_rmse_m"].get<double>() == doctest::Approx(std::sqrt(sum_rpe / static_cast<double>(n_rpe))));
    CHECK(n["fps"].get<double>() == doctest::Approx(static_cast<double>(spec.frames) / (sum_ms / 1000)));
    CHECK(n["kitti_t_err_pct"].is_null()); // a 15 m arc
    CHECK(n["peak_rss_mb"].is_null());     // the fixture's timings carry no memory
    CHECK(n["tracking_lost_events"] == 1);
    const std::string page = text_of(d.out + "/report.html");
    const auto table = page.find("<table id=\"numbers\">");
    REQUIRE(table != std::string::npos);
    CHECK(table < page.find("<h2>Summary</h2>")); // the page opens with them
    char ape[32];
    std::snprintf(ape, sizeof ape, "<td>%.4g</td>", n["ape_rmse_m"].get<double>());
    CHECK(page.find(ape, table) != std::string::npos);
}
