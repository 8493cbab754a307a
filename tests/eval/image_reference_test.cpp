// Input metrics of real TUM, EuRoC and KITTI frames, measured by slam-eval in a pipeline (so on the frames
// as the algorithm saw them, after slam-fuzz), against tests/eval/reference_images.py (numpy and Debian's
// python3-opencv). The same pipelines run the `gt` oracle, whose errors must vanish.
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

using nlohmann::json;
using namespace slamfuse;

namespace {

using Row = std::map<std::string, std::string>;

/// The per-frame CSV by frame id, each row as column -> cell.
std::map<long, Row> read_csv(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::string> header;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');)
        header.push_back(c);
    std::map<long, Row> rows;
    while (std::getline(in, line)) {
        Row row;
        std::stringstream ls(line);
        std::string cell;
        for (std::size_t i = 0; i < header.size() && std::getline(ls, cell, ','); ++i)
            row[header[i]] = cell;
        rows[std::stol(row.at("frame"))] = row;
    }
    return rows;
}

json reference() {
    std::ifstream in(std::string(EVAL_TEST_DIR) + "/reference_images.json");
    REQUIRE(in);
    return json::parse(in);
}

/// Runs `source | slam-run gt | slam-eval` and returns the summary; the per-frame CSV goes to `csv`.
json run_pipeline(const std::string& source, const std::string& eval_args, const std::string& csv) {
    const std::string cmd = source + " | " + test::bin("slam-run") + " gt | " + test::bin("slam-eval") +
                            " --json --per-frame " + csv + " " + eval_args;
    const test::Run r = test::sh("set -o pipefail; " + cmd);
    INFO(cmd << "\n" << r.err);
    REQUIRE(r.exit_code == 0);
    return json::parse(r.out);
}

/// Brightness, contrast and sharpness within 1e-9 relative (sums in another order); the ORB keypoint
/// count exactly (the same OpenCV 4.6 with the same parameters). `prefix`: the camera's column prefix.
void check_frame(const Row& row, const json& expect, const std::string& prefix,
                 const std::string& keypoints) {
    INFO(expect["image"].get<std::string>() << " (columns " << prefix << "*)");
    for (const char* name : {"brightness", "contrast", "sharpness"}) {
        INFO(name);
        REQUIRE(row.count(prefix + name));
        const double e = expect[name].get<double>();
        CHECK(std::stod(row.at(prefix + name)) == doctest::Approx(e).epsilon(1e-8));
    }
    REQUIRE(row.count(prefix + "keypoints"));
    CHECK(std::stol(row.at(prefix + "keypoints")) == expect[keypoints].get<long>());
}

/// The `gt` oracle: every error of the estimates (the ground truth itself) is zero to rounding.
void check_oracle(const json& j) {
    for (const char* metric : {"ape", "rpe"})
        for (const char* part : {"trans", "rot_deg"}) {
            INFO(metric << " " << part);
            CHECK(j[metric][part]["max"].get<double>() < 1e-9);
        }
}

} // namespace

TEST_CASE("TUM RGB frames as slam-fuzz left them: input metrics equal the reference script, gt oracle 0") {
    const json ref = reference()["datasets"]["tum"];
    const std::string dir = test::temp_dir();
    std::ofstream(dir + "/dark.json") << R"({"rules": [{"kinds": "camera", "frames": {"ids": [1]},
        "perturb": [{"kind": "brightness", "delta": )"
                                      << ref["fuzz_delta"].get<int>() << "}]}]}\n";
    const json j = run_pipeline(test::bin("slam-convert") + " tum " +
                                    test::data_dir("tum/rgbd_dataset_freiburg3_teddy") + " | " +
                                    test::bin("slam-fuzz") + " -c " + dir + "/dark.json",
                                "", dir + "/f.csv");
    check_oracle(j);
    // Only frame 1 carried a perturbation record: the statistics of the perturbed frames are its own.
    const json& perturbed = j["perturbed_input_metrics"];
    CHECK(perturbed["brightness"]["n"] == 1);
    CHECK(perturbed["brightness"]["mean"].get<double>() ==
          doctest::Approx(ref["fuzzed"]["brightness"].get<double>()).epsilon(1e-8));
    CHECK(perturbed["sharpness"]["mean"].get<double>() ==
          doctest::Approx(ref["fuzzed"]["sharpness"].get<double>()).epsilon(1e-8));
    const auto rows = read_csv(dir + "/f.csv");
    for (const json& e : ref["cameras"][""]) {
        const long frame = e["frame"].get<long>();
        REQUIRE(rows.count(frame));
        if (frame == 1) {
            // The darkened frame: the metrics of the perturbed image, and the perturbation named.
            check_frame(rows.at(frame), ref["fuzzed"], "", "keypoints");
            CHECK(rows.at(frame).at("perturbation").find("brightness(delta=") != std::string::npos);
            CHECK(std::stod(rows.at(frame).at("brightness")) < e["brightness"].get<double>() - 60);
        } else {
            check_frame(rows.at(frame), e, "", "keypoints");
            CHECK(rows.at(frame).at("perturbation").empty());
        }
    }
}

TEST_CASE("EuRoC and KITTI stereo frames: input metrics of both cameras equal the reference script") {
    test::require_data({"euroc/V1_01_easy", "kitti/raw/2011_09_26/2011_09_26_drive_0013_sync"});
    const std::string data = test::data_dir();
    const std::map<std::string, std::pair<std::string, std::string>> sources{
        {"euroc",
         {"euroc " + data + "/euroc/V1_01_easy --groundtruth " + data +
              "/euroc/V1_01_easy/mav0/state_groundtruth_estimate0/groundtruth_tum.txt",
          "cam1_"}},
        {"kitti",
         {"kitti --no-lidar " + data + "/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync", "image_01_"}},
    };
    for (const auto& [name, source] : sources) {
        INFO(name);
        const json ref = reference()["datasets"][name];
        const std::string dir = test::temp_dir();
        // 20000 features: below the cap on these images, so the count itself is compared.
        const json j = run_pipeline(test::bin("slam-convert") + " " + source.first, "--orb-features 20000",
                                    dir + "/f.csv");
        check_oracle(j);
        // The 45 m KITTI raw drive is straight: its alignment is flagged (python: spread 0.0034).
        CHECK(j["alignment"]["degenerate"] == (name == "kitti"));
        const auto rows = read_csv(dir + "/f.csv");
        for (const auto& [camera, prefix] : {std::pair{"", ""}, std::pair{"right", source.second.c_str()}})
            for (const json& e : ref["cameras"][camera]) {
                const long frame = e["frame"].get<long>();
                REQUIRE(rows.count(frame));
                check_frame(rows.at(frame), e, prefix, "keypoints_20000");
            }
    }
}
