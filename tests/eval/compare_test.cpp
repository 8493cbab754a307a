// slam-compare: the table of several results in every format, labels, settings that differ, box plots.
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using namespace slamfuse;

namespace {

/// A result as slam-eval --json writes it, with hand-chosen numbers.
std::string result(double ape_rmse, double rpe_rmse, const std::string& align, bool failed) {
    nlohmann::json j = {
        {"schema", "slamfuse.eval/1"},
        {"mode", "file"},
        {"settings", {{"alignment", align}}},
        {"pairs", 3},
        {"ape",
         {{"trans", {{"rmse", ape_rmse}, {"mean", 0.5}, {"median", 0.25}, {"std", nullptr}, {"max", 2}}}}},
        {"rpe", {{"trans", {{"rmse", rpe_rmse}, {"mean", 0.125}}}}},
        {"failure", {{"failed", failed}}}};
    return j.dump();
}

std::string write(const std::string& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

} // namespace

TEST_CASE("slam-compare: CSV, Markdown and LaTeX tables of hand-made results") {
    const std::string dir = test::temp_dir();
    const std::string a = write(dir + "/orb.json", result(1.5, 0.75, "se3", false));
    const std::string b = write(dir + "/kiss.json", result(0.1, 0.0625, "se3", true));
    const test::Run csv = test::sh(test::bin("slam-compare") + " --format csv " + a + " best=" + b);
    INFO(csv.err);
    REQUIRE(csv.exit_code == 0);
    CHECK(csv.out == "run,pairs,ape_rmse,ape_mean,ape_median,ape_std,ape_max,ape_rot_rmse,rpe_rmse,rpe_mean,"
                     "rpe_rot_rmse,kitti_t_err,kitti_r_err,fps,peak_rss,failed\n"
                     "orb,3,1.5,0.5,0.25,,2,,0.75,0.125,,,,,,0\n"
                     "best,3,0.10000000000000001,0.5,0.25,,2,,0.0625,0.125,,,,,,1\n");
    const test::Run md = test::sh(test::bin("slam-compare") + " --format markdown " + a);
    REQUIRE(md.exit_code == 0);
    CHECK(md.out.find("| run | pairs | ape_rmse (m) | ape_mean (m) |") == 0);
    CHECK(md.out.find("\n|---|---:|---:|") != std::string::npos);
    CHECK(md.out.find("| orb | 3 | 1.5 | 0.5 | 0.25 | - | 2 | - | 0.75 |") != std::string::npos);
    const test::Run tex = test::sh(test::bin("slam-compare") + " --format latex " + b);
    REQUIRE(tex.exit_code == 0);
    CHECK(tex.out.find("\\begin{tabular}{lrrrrrrrrrrrrrrr}") == 0);
    CHECK(tex.out.find("run & pairs & ape\\_rmse (m) &") != std::string::npos);
    CHECK(tex.out.find("kiss & 3 & 0.1 & 0.5 & 0.25 & -- & 2 &") != std::string::npos);
    CHECK(tex.out.find("\\end{tabular}") != std::string::npos);
}

TEST_CASE("slam-compare: repeated file names take their folder's name; other settings are a warning") {
    const std::string dir = test::temp_dir();
    std::filesystem::create_directories(dir + "/cell_a");
    std::filesystem::create_directories(dir + "/cell_b");
    write(dir + "/cell_a/eval.json", result(1, 1, "se3", false));
    write(dir + "/cell_b/eval.json", result(2, 2, "sim3", false));
    const test::Run r = test::sh(test::bin("slam-compare") + " --format csv " + dir + "/cell_a/eval.json " +
                                 dir + "/cell_b/eval.json");
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("\ncell_a,3,1,") != std::string::npos);
    CHECK(r.out.find("\ncell_b,3,2,") != std::string::npos);
    CHECK(r.err.find("slam-compare: warning: cell_b was computed with other settings than cell_a") !=
          std::string::npos);
    CHECK(r.err.find("sim3") != std::string::npos);
}

TEST_CASE("slam-compare: bad input is a one-line error") {
    const std::string dir = test::temp_dir();
    const test::Run missing = test::sh(test::bin("slam-compare") + " " + dir + "/none.json");
    CHECK(missing.exit_code == 1);
    CHECK(missing.err == "slam-compare: error: " + dir + "/none.json: cannot read\n");
    write(dir + "/other.json", R"({"schema": "slamfuse.diagnose/1"})");
    const test::Run other = test::sh(test::bin("slam-compare") + " " + dir + "/other.json");
    CHECK(other.exit_code == 1);
    CHECK(other.err.find("not a slam-eval result") != std::string::npos);
    const test::Run format = test::sh(test::bin("slam-compare") + " --format xml " + dir + "/other.json");
    CHECK(format.exit_code == 2);
}

TEST_CASE("slam-compare --plot: box plots of two real runs' errors kept by slam-eval --json-errors") {
    const std::string est = test::data_dir("estimates");
    const std::string gt = test::data_dir("tum/rgbd_dataset_freiburg2_desk") + "/groundtruth.txt";
    const std::string dir = test::temp_dir();
    const test::Run se3 = test::sh(test::bin("slam-eval") + " --json --json-errors --gt " + gt + " --est " +
                                   est + "/fr2_desk_ORB.txt > " + dir + "/se3.json");
    const test::Run kf = test::sh(test::bin("slam-eval") + " --json --json-errors --align sim3 --gt " + gt +
                                  " --est " + est + "/fr2_desk_ORB_kf_mono.txt > " + dir + "/mono.json");
    REQUIRE(se3.exit_code == 0);
    REQUIRE(kf.exit_code == 0);
    std::ifstream in(dir + "/se3.json");
    const auto j = nlohmann::json::parse(in);
    // The series hold one APE per pair and one RPE per RPE pair: their RMSE and counts are the numpy
    // reference's (tests/eval/reference_metrics.py, case "fr2 ORB se3 frames": slam-eval's defaults).
    std::ifstream ref_in(std::string(EVAL_TEST_DIR) + "/reference_values.json");
    const auto ref = nlohmann::json::parse(ref_in)["cases"][0]["expect"];
    const auto rmse = [](const nlohmann::json& values) {
        double sum = 0;
        for (const auto& v : values)
            sum += v.get<double>() * v.get<double>();
        return std::sqrt(sum / static_cast<double>(values.size()));
    };
    const auto& ape = j["errors"]["ape_trans_m"];
    CHECK(ape.size() == ref["pairs"].get<std::size_t>());
    CHECK(rmse(ape) == doctest::Approx(ref["ape"]["trans"]["rmse"].get<double>()).epsilon(1e-6));
    CHECK(j["errors"]["rpe_trans_m"].size() == ref["rpe"]["trans"]["n"].get<std::size_t>());
    CHECK(rmse(j["errors"]["rpe_trans_m"]) ==
          doctest::Approx(ref["rpe"]["trans"]["rmse"].get<double>()).epsilon(1e-6));
    CHECK(j["errors"]["time_s"].size() == ape.size());
    // Every setting and the inputs with their SHA-256, as sha256sum computes it.
    CHECK(j["settings"]["association_requested"] == "auto");
    CHECK(j["settings"]["association"] == "nearest");
    CHECK(j["settings"]["max_dt"] == 0.01);
    CHECK(j["settings"]["alignment"] == "se3");
    CHECK(j["settings"]["rpe"]["delta"] == 1.0);
    CHECK(j["settings"]["rpe"]["unit"] == "f");
    CHECK(j["settings"]["rpe"]["all_pairs"] == false);
    CHECK(j["tool"]["name"] == "slam-eval");
    REQUIRE(j["inputs"].size() == 2);
    const test::Run sum = test::sh("sha256sum " + gt + " " + est + "/fr2_desk_ORB.txt | cut -c1-64");
    CHECK(sum.out == j["inputs"][0]["sha256"].get<std::string>() + "\n" +
                         j["inputs"][1]["sha256"].get<std::string>() + "\n");
    CHECK(j["inputs"][0]["role"] == "gt");
    CHECK(j["inputs"][1]["bytes"] == std::filesystem::file_size(est + "/fr2_desk_ORB.txt"));
    const test::Run r = test::sh(test::bin("slam-compare") + " --plot " + dir + "/plots " + dir +
                                 "/se3.json " + dir + "/mono.json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("other settings") != std::string::npos); // se3 against sim3
    for (const char* name : {"ape_box", "rpe_box", "ape_over_time"}) {
        CHECK(std::filesystem::file_size(dir + "/plots/" + name + ".png") > 5000);
        CHECK(std::filesystem::exists(dir + "/plots/" + std::string(name) + ".svg"));
    }
    write(dir + "/plain.json", result(1, 1, "se3", false)); // no "errors"
    const test::Run none =
        test::sh(test::bin("slam-compare") + " --plot " + dir + "/p2 " + dir + "/plain.json");
    CHECK(none.exit_code == 1);
    CHECK(none.err.find("no result kept its errors: make them with slam-eval --json --json-errors") !=
          std::string::npos);
}

TEST_CASE("slam-compare: stream-mode results name their algorithm, dataset and perturbation") {
    const std::string dir = test::temp_dir();
    write(dir + "/bright.json", R"({"frames": [{"id_range": [3, 5], "camera": ["brightness"],)"
                                R"( "sensor_settings": {"camera": {"brightness": 40}}}]})");
    const test::Run r = test::sh(
        test::bin("stream-fixture") + " make --frames 10 | " + test::bin("slam-fuzz") + " -c " + dir +
        "/bright.json | " + test::bin("slam-run") + " gt | " + test::bin("slam-eval") + " --json > " + dir +
        "/run.json && " + test::bin("slam-compare") + " --format csv " + dir + "/run.json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    // The fixture's stream info (tests/support: dataset "sample", sequence "seq-01"), slam-run's algorithm,
    // and slam-fuzz's description of the config above (SLAMFuse's brightness: a delta of 40).
    CHECK(r.out.rfind("run,algorithm,dataset,perturbation,pairs,", 0) == 0);
    CHECK(r.out.find("\nrun,gt,sample/seq-01,brightness(delta=40),") != std::string::npos);
}
