// slam-eval --plot DIR: the figures and the data drawn, checked against tests/eval/reference_metrics.py.
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <doctest/doctest.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

using nlohmann::json;
using namespace slamfuse;

namespace {

/// Column `col` (1-based) of a whitespace-separated data file.
std::vector<double> column(const std::string& path, int col) {
    std::ifstream in(path);
    std::vector<double> out;
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        double v = 0;
        for (int k = 0; k < col; ++k)
            words >> v;
        if (words) out.push_back(v);
    }
    return out;
}

double rmse(const std::vector<double>& v) {
    double s = 0;
    for (double x : v)
        s += x * x;
    return std::sqrt(s / static_cast<double>(v.size()));
}

/// Width and height from a PNG's IHDR (0, 0 when the file is not a PNG).
std::pair<unsigned, unsigned> png_size(const std::string& path) {
    const auto bytes = test::read_file(path);
    const unsigned char sig[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() < 24 || std::memcmp(bytes.data(), sig, 8) != 0) return {0, 0};
    auto be32 = [&](std::size_t at) {
        unsigned v = 0;
        for (std::size_t i = 0; i < 4; ++i)
            v = v << 8 | static_cast<unsigned>(bytes[at + i]);
        return v;
    };
    return {be32(16), be32(20)};
}

} // namespace

TEST_CASE("slam-eval --plot: five figures as PNG and SVG, the data drawn are the reference errors") {
    const std::string data = test::data_dir("estimates");
    test::require_data({"tum/rgbd_dataset_freiburg2_desk"});
    std::ifstream in(std::string(EVAL_TEST_DIR) + "/reference_values.json");
    REQUIRE(in);
    const json reference = json::parse(in);
    const json& c = reference["cases"][0]; // fr2 ORB, SE(3), RPE per frame: slam-eval's defaults
    REQUIRE(c["name"] == "fr2 ORB se3 frames");
    const std::string dir = test::temp_dir() + "/plots";
    const test::Run r = test::sh(test::bin("slam-eval") + " --gt " + test::data_dir() +
                                 "/tum/rgbd_dataset_freiburg2_desk/groundtruth.txt --est " + data +
                                 "/fr2_desk_ORB.txt --plot " + dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    for (const char* name :
         {"trajectory_top", "trajectory_side", "ape_on_path", "errors_over_time", "rpe_by_length"}) {
        INFO(name);
        const auto [w, h] = png_size(dir + "/" + name + ".png");
        CHECK(w >= 900);
        CHECK(h >= 500);
        std::ifstream svg(dir + "/" + std::string(name) + ".svg");
        std::stringstream text;
        text << svg.rdbuf();
        CHECK(text.str().find("<svg") != std::string::npos);
        CHECK(text.str().find("</svg>") != std::string::npos);
    }
    const auto ape = column(dir + "/data/pairs.dat", 7);
    CHECK(ape.size() == c["expect"]["pairs"].get<std::size_t>());
    CHECK(rmse(ape) == doctest::Approx(c["expect"]["ape"]["trans"]["rmse"].get<double>()).epsilon(1e-6));
    // Five boxes of rpg's default lengths, 10 % to 50 % of the path.
    const auto boxes = column(dir + "/data/rpe_by_length.dat", 1);
    REQUIRE(!boxes.empty());
    CHECK(*std::max_element(boxes.begin(), boxes.end()) == 5);
    const auto rpe = column(dir + "/data/rpe.dat", 2);
    CHECK(rpe.size() == c["expect"]["rpe"]["trans"]["n"].get<std::size_t>());
    CHECK(rmse(rpe) == doctest::Approx(c["expect"]["rpe"]["trans"]["rmse"].get<double>()).epsilon(1e-6));
}

TEST_CASE("slam-eval --plot: a missing gnuplot or a stream without ground truth is a one-line error") {
    const std::string data = test::data_dir("estimates");
    const std::string dir = test::temp_dir();
    const test::Run no_gnuplot =
        test::sh(test::bin("slam-eval") + " --gt " + data + "/fr2_desk_ORB.txt --est " + data +
                 "/fr2_desk_ORB.txt --plot " + dir + "/p --gnuplot /nonexistent/gp");
    CHECK(no_gnuplot.exit_code == 1);
    CHECK(no_gnuplot.err.find("slam-eval: error: --plot: cannot run '/nonexistent/gp': install gnuplot") !=
          std::string::npos);
    CHECK(no_gnuplot.out.find("APE") != std::string::npos); // the results were printed first
    const test::Run no_gt = test::sh(test::bin("stream-fixture") + " make --frames 20 | " +
                                     test::bin("slam-eval") + " --plot " + dir + "/q");
    INFO(no_gt.err);
    CHECK(no_gt.exit_code == 1);
    CHECK(no_gt.err.find("--plot: nothing to plot") != std::string::npos);
}
