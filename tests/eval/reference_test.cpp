// slam-eval on the real trajectories against values from tests/eval/reference_metrics.py (numpy), and its
// evo / KITTI devkit / rpg options against tests/eval/reference_options.py, run here.
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <fstream>
#include <nlohmann/json.hpp>

using nlohmann::json;
using namespace slamfuse;

namespace {

std::string quote(const std::string& s) {
    return "'" + s + "'";
}

/// Every number in `expect` must be in `got` at the same place: integers exactly, reals within 1e-6
/// relative (1e-9 absolute), nulls as nulls.
void compare(const json& expect, const json& got, const std::string& where) {
    if (expect.is_object()) {
        for (const auto& [k, v] : expect.items()) {
            INFO(where << "." << k);
            REQUIRE(got.contains(k));
            compare(v, got[k], where + "." + k);
        }
    } else if (expect.is_array()) {
        REQUIRE(got.is_array());
        REQUIRE(got.size() == expect.size());
        for (std::size_t i = 0; i < expect.size(); ++i)
            compare(expect[i], got[i], where + "[" + std::to_string(i) + "]");
    } else if (expect.is_null()) {
        INFO(where);
        CHECK(got.is_null());
    } else if (expect.is_number_integer()) {
        INFO(where);
        CHECK(got.get<long long>() == expect.get<long long>());
    } else {
        INFO(where);
        REQUIRE(got.is_number());
        const double e = expect.get<double>(), g = got.get<double>();
        CHECK(std::abs(g - e) <= std::max(1e-9, 1e-6 * std::abs(e)));
    }
}

} // namespace

TEST_CASE("real trajectories match the independent reference script") {
    std::ifstream in(std::string(EVAL_TEST_DIR) + "/reference_values.json");
    REQUIRE(in);
    const json reference = json::parse(in);
    const std::vector<std::string> path_options{"--gt", "--est", "--gt-times", "--est-times"};
    for (const auto& c : reference["cases"]) {
        const std::string name = c["name"];
        INFO("case: " << name);
        std::string cmd = test::bin("slam-eval") + " --json";
        const auto& args = c["args"];
        for (std::size_t i = 0; i < args.size(); ++i) {
            std::string a = args[i];
            const bool is_path = i > 0 && std::find(path_options.begin(), path_options.end(),
                                                    std::string(args[i - 1])) != path_options.end();
            if (is_path && a.rfind("bag:", 0) == 0) { // bag:FILE:TOPIC
                const std::size_t topic = std::min(a.find(':', 4), a.size());
                a = "bag:" + test::data_dir(a.substr(4, topic - 4)) + a.substr(topic);
            } else if (is_path)
                a = test::data_dir(a);
            cmd += ' ';
            cmd += quote(a);
        }
        const test::Run run = test::sh(cmd);
        INFO(cmd << "\n" << run.err);
        REQUIRE(run.exit_code == 0);
        const json got = json::parse(run.out);
        CHECK(got["schema"] == "slamfuse.eval/1");
        compare(c["expect"], got, name);
        // Where the rotations come from quaternions, evo's acos of the trace gives the same angles.
        if (c["evo_rotation_equal"].get<bool>()) compare(c["evo_rotation"], got, name + " (evo's acos)");
    }
}

TEST_CASE("options (t-offset, time window, plane, posyaw, KITTI by speed and over sequences, rpg "
          "sub-trajectories) match the independent reference script") {
    test::require_data({"tum/rgbd_dataset_freiburg2_desk", "tum/rgbd_dataset_freiburg1_xyz", "estimates",
                        "euroc/V1_02_medium", "kitti/odometry/dataset/poses"});
    const std::string dir = test::temp_dir();
    const test::Run script =
        test::sh("/usr/bin/python3 " + quote(std::string(EVAL_TEST_DIR) + "/reference_options.py") + " " +
                 quote(test::data_dir()) + " " + quote(dir));
    INFO(script.err);
    REQUIRE(script.exit_code == 0);
    const json reference = json::parse(script.out);
    REQUIRE(reference["cases"].size() == 17);
    for (const auto& c : reference["cases"]) {
        const std::string name = c["name"];
        INFO("case: " << name);
        std::string cmd = test::bin("slam-eval") + " --json";
        for (const auto& a : c["args"])
            cmd += " " + quote(a.get<std::string>());
        const test::Run run = test::sh(cmd);
        INFO(cmd << "\n" << run.err);
        REQUIRE(run.exit_code == 0);
        const json got = json::parse(run.out);
        compare(c["expect"], got, name);
        if (c.contains("mean_of_means_t_err_pct")) { // the devkit's pooled mean is not the mean of means
            const double pooled = got["kitti"]["t_err_pct"], means = c["mean_of_means_t_err_pct"];
            CHECK(std::abs(pooled - means) > 0.1);
        }
    }
}
