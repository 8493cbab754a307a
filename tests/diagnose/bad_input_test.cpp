// Bad input: what is missing is named with the command that adds it, and what can be done is done.
#include "support_diag.hpp"

#include <doctest/doctest.h>
#include <filesystem>
#include <set>

using namespace slamfuse::test;
namespace fs = std::filesystem;

namespace {
std::set<std::pair<int, int>> windows_of(const nlohmann::json& j) {
    std::set<std::pair<int, int>> out;
    for (const auto& w : j["windows"])
        out.insert({w["first_frame"].get<int>(), w["last_frame"].get<int>()});
    return out;
}
} // namespace

TEST_CASE("diagnose bad input: a stream without metric records (never through slam-eval)") {
    InjectedFailure spec;
    spec.metrics = false;
    const Diagnosed d(spec, "--window 3");
    INFO(d.run.err);
    REQUIRE(d.run.exit_code == 0);
    CHECK(d.run.err.find("slam-diagnose: warning: no metric records") != std::string::npos);
    CHECK(d.run.err.find("slam-eval --emit-stream -") != std::string::npos);
    // Still possible: events (lost at 27, relocalised at 35) and the estimate's jump back at 35, each with
    // 3 frames either side (no APE fills the frames between), timings, plots.
    CHECK(windows_of(d.json) == std::set<std::pair<int, int>>{{24, 30}, {32, 38}});
    CHECK(d.json["correlations"].empty());
    CHECK(fs::exists(d.out + "/plots/timeline.png"));
    CHECK(fs::exists(d.out + "/plots/trajectory.png"));
    CHECK(fs::exists(d.out + "/report.html"));
}

TEST_CASE("diagnose bad input: a stream without ground truth (no APE/RPE)") {
    InjectedFailure spec;
    spec.ground_truth = false;
    const Diagnosed d(spec, "--ape 0.3 --window 3");
    INFO(d.run.err);
    REQUIRE(d.run.exit_code == 0);
    CHECK(d.run.err.find("warning: no ground truth") != std::string::npos);
    CHECK(d.run.err.find("slam-convert") != std::string::npos);
    CHECK(d.json["primary_error"].is_null());
    REQUIRE(windows_of(d.json) == std::set<std::pair<int, int>>{{24, 30}, {32, 38}}); // events, pose jump
    const auto& b = d.json["windows"][0]["metrics"];
    bool brightness = false;
    for (const auto& m : b)
        brightness = brightness || m["metric"] == "brightness";
    CHECK(brightness); // the input metrics still compare with the baseline
    CHECK(fs::exists(d.out + "/plots/trajectory.png"));
}

TEST_CASE("diagnose bad input: a stream without images gets no thumbnails, the rest as usual") {
    InjectedFailure spec;
    spec.images = false;
    const Diagnosed d(spec);
    INFO(d.run.err);
    REQUIRE(d.run.exit_code == 0);
    CHECK(d.run.err.find("warning: no images or LiDAR scans") != std::string::npos);
    REQUIRE(d.json["windows"].size() == 1);
    CHECK(d.json["windows"][0]["thumbnails"].empty());
    CHECK_FALSE(fs::exists(d.out + "/thumbs"));
}

TEST_CASE("diagnose bad input: a sample stream with no estimates, and one cut short") {
    const std::string dir = temp_dir();
    Run r = sh(bin("stream-fixture") + " make --frames 5 | " + bin("slam-diagnose") + " -o " + dir + "/a");
    CHECK(r.exit_code == 0);
    CHECK(r.err.find("no estimated poses") != std::string::npos);
    CHECK(r.err.find("slam-run ALGO") != std::string::npos);
    CHECK(fs::exists(dir + "/a/diagnosis.json"));
    CHECK(fs::exists(dir + "/a/thumbs") == false); // no windows, so no failure points to show

    r = sh(bin("stream-fixture") + " make --frames 5 --no-end | " + bin("slam-diagnose") + " -o " + dir +
           "/b");
    CHECK(r.exit_code == 3);
    CHECK(r.err.find("slam-diagnose: error: input stream:") != std::string::npos);
    const auto j = json_of(dir + "/b/diagnosis.json");
    CHECK(j["frames"] == 5); // every frame before the cut
    CHECK(j["fault"].is_string());
}

TEST_CASE("diagnose bad input: malformed CSV, missing output folder option, bad options") {
    const std::string dir = temp_dir();
    {
        std::ofstream(dir + "/bad.csv") << "time,frame,ape,rpe,brightness,perturbation,compute_ms\n1.0,0,0.1,"
                                           ",120,,5\n1.1,x,0.1,,120,,5\n";
    }
    Run r = sh(bin("slam-diagnose") + " --csv " + dir + "/bad.csv -o " + dir + "/out");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("bad.csv:3: 'x' is not a number") != std::string::npos);
    { std::ofstream(dir + "/other.csv") << "a,b,c\n1,2,3\n"; }
    r = sh(bin("slam-diagnose") + " --csv " + dir + "/other.csv -o " + dir + "/out");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("not a slam-eval per-frame CSV") != std::string::npos);
    r = sh(bin("slam-diagnose") + " --csv " + dir + "/bad.csv");
    CHECK(r.exit_code == 2);
    r = sh(bin("slam-diagnose") + " --csv " + dir + "/bad.csv -o " + dir + "/out --max-lag -1");
    CHECK(r.exit_code == 2);
    // A CSV says what it lacks: poses, events and images.
    {
        std::ofstream(dir + "/ok.csv") << "time,frame,ape,rpe,brightness,perturbation,compute_ms\n1.0,0,0.1,,"
                                          "120,,5\n1.1,1,0.1,0.01,121,,5\n";
    }
    r = sh(bin("slam-diagnose") + " --csv " + dir + "/ok.csv -o " + dir + "/ok");
    CHECK(r.exit_code == 0);
    CHECK(r.err.find("pass the enriched stream instead (slam-eval --emit-stream FILE)") != std::string::npos);
}
