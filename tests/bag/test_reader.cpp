// lib/bag and slam-eval's bag:FILE:TOPIC on the shared sample bags, against tests/bag/reference_bags.json
// (written by reference_bags.py with Debian's python3-rosbag).
#include "bag/bag.hpp"
#include "bag/trajectory.hpp"
#include "geometry/se3.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace slamfuse;

namespace {

nlohmann::json reference() {
    std::ifstream in(std::string(BAG_TEST_DIR) + "/reference_bags.json");
    return nlohmann::json::parse(in);
}

void check_pose(const geometry::Trajectory& t, std::size_t i, const nlohmann::json& ref) {
    INFO("pose " << i);
    CHECK(t.stamps_ns[i] == ref["stamp_ns"].get<std::int64_t>());
    const stream::Pose p = geometry::to_stream(t.poses[i]);
    for (int k = 0; k < 3; ++k)
        CHECK(p.t[std::size_t(k)] == doctest::Approx(ref["t"][k].get<double>()).epsilon(1e-12));
    // q and -q are the same rotation. The bag's quaternions are normalised on the way through the
    // rotation matrix: agreement to 1e-7 (the stored values are not unit to the last digit).
    const double sign = p.q[3] * ref["q"][3].get<double>() < 0 ? -1 : 1;
    for (int k = 0; k < 4; ++k)
        CHECK(sign * p.q[std::size_t(k)] == doctest::Approx(ref["q"][k].get<double>()).epsilon(1e-7));
}

} // namespace

TEST_CASE("shared bags: topics, types and counts as python3-rosbag reads them") {
    const auto bags = reference()["bags"]; // items() of a temporary would dangle
    for (const auto& [name, ref] : bags.items()) {
        INFO(name);
        const bag::Bag b(test::data_dir("bags/") + name);
        const auto topics = b.topics();
        CHECK(topics.size() == ref["topics"].size());
        for (const auto& t : topics) {
            CHECK(t.type == ref["topics"][t.name]["type"].get<std::string>());
            CHECK(t.messages == ref["topics"][t.name]["messages"].get<std::uint64_t>());
        }
    }
}

TEST_CASE("shared bags: pose topics, including /tf of the lz4 bag") {
    const auto bags = reference()["bags"];
    for (const auto& [name, ref] : bags.items())
        for (const auto& [topic, poses] : ref["poses"].items()) {
            INFO(name << " " << topic);
            bag::BagSpec spec;
            REQUIRE(bag::parse_bag_spec("bag:" + test::data_dir("bags/") + name + ":" + topic, spec));
            const geometry::Trajectory t = bag::read_bag_trajectory(spec);
            const std::size_t n = poses["count"].get<std::size_t>();
            REQUIRE(t.size() == n);
            check_pose(t, 0, poses["first"]);
            check_pose(t, n / 2, poses["middle"]);
            check_pose(t, n - 1, poses["last"]);
        }
}

TEST_CASE("slam-eval bag:FILE:/tf on the lz4 bag: every pose paired, zero error against itself") {
    const std::string tf = "bag:" + test::data_dir("bags/tf_example.bag") + ":/tf";
    const test::Run r = test::sh(test::bin("slam-eval") + " --gt " + tf + " --est " + tf +
                                 "@base_footprint --align none --json");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["pairs"].get<std::size_t>() ==
          reference()["bags"]["tf_example.bag"]["poses"]["/tf@base_footprint"]["count"].get<std::size_t>());
    CHECK(j["ape"]["trans"]["max"].get<double>() == 0);
}
