// slam-diagnose on an enriched stream with a known injected failure (built by hand: no visual algorithm
// exists in the repo yet), on the same values as a per-frame CSV, and through the real tools.
#include "support_diag.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <doctest/doctest.h>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

using namespace slamfuse::test;
namespace fs = std::filesystem;

namespace {

const nlohmann::json* metric_change(const nlohmann::json& window, const std::string& name) {
    for (const auto& m : window["metrics"])
        if (m["metric"] == name) return &m;
    return nullptr;
}

double light_brightness() {
    return (120.0 * (64 * 48 - 256) + 250.0 * 256) / (64 * 48);
} // 130.833...
double dark_brightness() {
    return (20.0 * (64 * 48 - 256) + 150.0 * 256) / (64 * 48);
} // 30.833...

} // namespace

TEST_CASE("diagnose --error chooses the error the input metrics are ranked against") {
    const Diagnosed ape({}, "--error ape");
    REQUIRE(ape.run.exit_code == 0);
    CHECK(ape.json["primary_error"] == "ape");
    const Diagnosed bad({}, "--error ate");
    CHECK(bad.run.exit_code == 2);
    CHECK(bad.run.err.find("--error") != std::string::npos);
}

TEST_CASE("diagnose stream: one window covers the darkened, lost frames, brightness correlates most") {
    const Diagnosed d;
    INFO(d.run.err);
    REQUIRE(d.run.exit_code == 0);
    const auto& j = d.json;
    CHECK(j["schema"] == "slamfuse.diagnose/1");
    CHECK(j["frames"] == 60);
    CHECK(j["warnings"].empty());
    // APE = 0.2 (f - 26) + wobble on frames 27..34: above 0.3 from frame 28; the lost event at 27; the
    // jump back at 35 (RPE 1.6 m). With 3 frames either side they merge into frames 24..38.
    REQUIRE(j["windows"].size() == 1);
    const auto& w = j["windows"][0];
    CHECK(w["first_frame"] == 24);
    CHECK(w["last_frame"] == 38);
    std::set<int> fois;
    for (const auto& f : w["frames_of_interest"])
        fois.insert(f.get<int>());
    for (int f = 27; f <= 35; ++f)
        CHECK(fois.count(f) == 1);
    CHECK(fois.count(26) == 0);
    CHECK(fois.count(36) == 0);
    CHECK(w["peak_frame"] == 34);
    CHECK(w["peak_error"].get<double>() == doctest::Approx(1.6 + 0.001 * ((34 * 7) % 5)));
    REQUIRE(w["events"].size() == 2);
    CHECK(w["events"][0]["kind"] == "tracking-lost");
    CHECK(w["events"][0]["frame"] == 27);
    CHECK(w["events"][1]["kind"] == "relocalised");
    CHECK(w["perturbations"] == nlohmann::json::array({"brightness(delta=-100)"}));
    // Brightness: baseline = the 45 frames outside 24..38 (all light); during: 10 dark + 5 light frames;
    // before: frames 21..23 (light).
    const auto* b = metric_change(w, "brightness");
    REQUIRE(b);
    CHECK((*b)["baseline_mean"].get<double>() == doctest::Approx(light_brightness()));
    CHECK((*b)["baseline_std"].get<double>() == doctest::Approx(0));
    CHECK((*b)["during_mean"].get<double>() ==
          doctest::Approx((10 * dark_brightness() + 5 * light_brightness()) / 15));
    CHECK((*b)["before_mean"].get<double>() == doctest::Approx(light_brightness()));
    CHECK((*b)["relative"].get<double>() ==
          doctest::Approx((10 * dark_brightness() + 5 * light_brightness()) / 15 / light_brightness() - 1));
    CHECK(j["primary_error"] == "rpe"); // --error auto: RPE when the run has it
    REQUIRE(!j["most_correlated"]["inputs"].empty());
    CHECK(j["most_correlated"]["inputs"][0] == "brightness");
    CHECK(j["most_correlated"]["perturbations"] == nlohmann::json::array({"perturbed_brightness"}));
    // Restart: slam-run's recorded words without its --from-frame, then the window's range.
    CHECK(w["restart"]["replay"] == "slam-run vo --param 'a b=1' --from-frame 24 --max-frames 15");
    CHECK(w["restart"]["pipeline"] == "slam-convert synthetic --frames 60 | slam-fuzz -c dark.json | "
                                      "slam-run vo --param 'a b=1' --from-frame 24 --max-frames 15");
    CHECK(d.run.out.find("replay: slam-run vo") != std::string::npos);
}

TEST_CASE("diagnose stream: plots as PNG and SVG, thumbnails showing the frames' real brightness") {
    const Diagnosed d;
    REQUIRE(d.run.exit_code == 0);
    for (const std::string name : {"timeline", "trajectory", "error_vs_metrics"}) {
        INFO(name);
        const cv::Mat png = cv::imread(d.out + "/plots/" + name + ".png");
        REQUIRE(!png.empty());
        CHECK(png.cols >= 900);
        cv::Scalar mean, sd;
        cv::meanStdDev(png, mean, sd);
        CHECK(sd[0] > 10); // not a blank canvas
        const std::string svg = text_of(d.out + "/plots/" + name + ".svg");
        CHECK(svg.find("<svg") != std::string::npos);
        CHECK(svg.find("</svg>") != std::string::npos);
    }
    const auto& thumbs = d.json["windows"][0]["thumbnails"];
    REQUIRE(thumbs.size() == 5); // the top frame and 2 either side
    const auto known = known_frames({});
    int failure_points = 0;
    for (const auto& t : thumbs) {
        const cv::Mat img = cv::imread(d.out + "/" + t["path"].get<std::string>(), cv::IMREAD_GRAYSCALE);
        REQUIRE(!img.empty());
        CHECK(img.cols == 64);
        CHECK(cv::mean(img)[0] ==
              doctest::Approx(known[t["frame"].get<std::size_t>()].brightness).epsilon(0.03));
        failure_points += t["failure_point"].get<bool>();
    }
    CHECK(failure_points == 1);
}

TEST_CASE("diagnose correlations: the same as an independent Python computation, stream and CSV alike") {
    const Diagnosed d;
    REQUIRE(d.run.exit_code == 0);
    const std::string csv = d.dir + "/frames.csv";
    write_injected_csv(csv, {});
    const Run from_csv =
        sh(bin("slam-diagnose") + " --csv " + csv + " -o " + d.dir + "/csv --ape 0.3 --window 3");
    INFO(from_csv.err);
    REQUIRE(from_csv.exit_code == 0);
    const auto csv_json = json_of(d.dir + "/csv/diagnosis.json");
    const Run ref =
        sh("python3 " SLAMFUSE_SOURCE_DIR "/tests/diagnose/reference_correlation.py " + csv + " 3");
    REQUIRE(ref.exit_code == 0);
    const auto expected = nlohmann::json::parse(ref.out);
    int compared = 0;
    for (const auto* j : {&d.json, &csv_json}) {
        for (const auto& c : (*j)["correlations"]) {
            if (c["error"] != "ape" || !expected.contains(c["metric"].get<std::string>())) continue;
            for (const auto& l : c["lags"]) {
                const auto& e = expected[c["metric"].get<std::string>()][std::to_string(l["lag"].get<int>())];
                INFO(c["metric"], " lag ", l["lag"]);
                CHECK(l["n"] == e[0]);
                CHECK(l["pearson"].get<double>() == doctest::Approx(e[1].get<double>()).epsilon(1e-9));
                CHECK(l["spearman"].get<double>() == doctest::Approx(e[2].get<double>()).epsilon(1e-9));
                ++compared;
            }
        }
    }
    CHECK(compared == 2 * 2 * 7); // brightness and keypoints, 7 lags, both inputs
    // The CSV run finds the same window (no events there: it starts at the first APE above 0.3 - 3).
    REQUIRE(csv_json["windows"].size() == 1);
    CHECK(csv_json["windows"][0]["last_frame"] == 38);
    CHECK(csv_json["most_correlated"]["inputs"][0] == "brightness");
}

TEST_CASE("diagnose end to end: stream-fixture | slam-fuzz darkening frames 10-14 | slam-run gt | slam-eval "
          "| slam-diagnose") {
    if (!fs::exists(bin("slam-fuzz"))) {
        MESSAGE("slam-fuzz is not built in this tree: skipped");
        return;
    }
    const std::string dir = temp_dir();
    write_file(dir + "/dark.json", [] {
        const std::string s =
            R"({"rules": [{"name": "dark", "kinds": ["camera"], "frames": {"ranges": [[10, 14]]},
                                   "perturb": [{"kind": "brightness", "delta": -100}]}]})";
        std::vector<std::byte> b(s.size());
        std::memcpy(b.data(), s.data(), s.size());
        return b;
    }());
    const Run r =
        sh(bin("stream-fixture") + " make --frames 30 --width 64 --height 48 | " + bin("slam-fuzz") + " -c " +
           dir + "/dark.json | " + bin("slam-run") + " gt | " + bin("slam-eval") +
           " --align origin --emit-stream - 2>/dev/null | " + bin("slam-diagnose") + " -o " + dir + "/diag");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = json_of(dir + "/diag/diagnosis.json");
    CHECK(j["frames"] == 30);
    CHECK(j["algorithm"] == "gt");
    // The oracle never fails: APE is exactly 0 everywhere, so no window and no defined correlation.
    CHECK(j["windows"].empty());
    for (const auto& c : j["correlations"])
        CHECK(c["best"]["spearman"].is_null());
    CHECK(j["warnings"].empty());
    // The brightness slam-eval measured falls on exactly the perturbed frames: sample pixels are
    // (7f + 3x + 5y) mod 256, so a delta of -100 (saturating) takes the mean down by tens of levels.
    std::istringstream data(text_of(dir + "/diag/plots/data/frames.dat"));
    std::string line;
    std::getline(data, line);
    std::vector<std::string> head;
    {
        std::istringstream h(line.substr(2));
        for (std::string w; h >> w;)
            head.push_back(w);
    }
    const auto column = std::find(head.begin(), head.end(), "brightness") - head.begin();
    const auto perturbed = std::find(head.begin(), head.end(), "perturbed_brightness") - head.begin();
    REQUIRE(column < static_cast<long>(head.size()));
    REQUIRE(perturbed < static_cast<long>(head.size()));
    std::vector<double> brightness;
    for (int f = 0; std::getline(data, line); ++f) {
        std::istringstream row(line);
        std::vector<std::string> cells;
        for (std::string w; row >> w;)
            cells.push_back(w);
        brightness.push_back(std::stod(cells[column]));
        CHECK(std::stod(cells[perturbed]) == (f >= 10 && f <= 14 ? 1 : 0));
    }
    REQUIRE(brightness.size() == 30);
    for (int f = 10; f <= 14; ++f) {
        CHECK(brightness[f] < brightness[9] - 40);
        CHECK(brightness[f] < brightness[15] - 40);
    }
    CHECK(fs::exists(dir + "/diag/report.html"));
}

TEST_CASE("diagnose end to end: a LiDAR stream gets top views of its scans around each failure point") {
    const std::string dir = temp_dir();
    // Every frame of the oracle takes more than 10 ns: frames of interest from --time; the sample scans are
    // 500 points on a circle of radius 10 m.
    const Run r = sh(bin("stream-fixture") + " make --frames 30 --points 500 | " + bin("slam-run") +
                     " gt | " + bin("slam-eval") + " --align origin --emit-stream - 2>/dev/null | " +
                     bin("slam-diagnose") + " -o " + dir + "/diag --time 0.00000001 --window 2");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = json_of(dir + "/diag/diagnosis.json");
    REQUIRE(!j["windows"].empty());
    int scans = 0;
    for (const auto& t : j["windows"][0]["thumbnails"]) {
        const std::string path = t["path"];
        if (path.rfind("thumbs/scan_", 0) != 0) continue;
        const cv::Mat png = cv::imread(dir + "/diag/" + path);
        REQUIRE(!png.empty());
        CHECK(png.cols == 360);
        ++scans;
    }
    CHECK(scans >= 3);
}
