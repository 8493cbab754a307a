// slam-eval file mode end to end: the georeferenced precision case, per-frame CSV, --check, errors.
#include "geometry/trajectory_io.hpp"
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

using namespace slamfuse;
using nlohmann::json;

namespace {

std::string eval_cmd(const std::string& args) {
    return test::bin("slam-eval") + " " + args;
}

std::string text_of(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t data_lines(const std::string& path) {
    std::ifstream in(path);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);)
        n += !line.empty() && line[0] != '#';
    return n;
}

/// The georeferenced trajectory moved by x -> s R x + t, written as TUM.
std::string moved_copy(const std::string& dir, double s, double yaw, const Eigen::Vector3d& t) {
    geometry::Trajectory traj = geometry::read_trajectory(test::data_dir("estimates/georeferenced.tum"));
    const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    for (auto& P : traj.poses) {
        P.translation() = s * R * P.translation() + t;
        P.linear() = R * P.linear();
    }
    const std::string path = dir + "/moved.tum";
    geometry::write_trajectory(path, traj, geometry::TrajectoryFormat::Tum);
    return path;
}

} // namespace

TEST_CASE("georeferenced.tum: UTM coordinates near 5e6 m lose no precision") {
    const std::string dir = test::temp_dir();
    const std::string gt = test::data_dir("estimates/georeferenced.tum");
    const std::size_t poses = data_lines(gt);
    {
        // A pure shift with no alignment: every APE is |d| exactly.
        const std::string est = moved_copy(dir, 1.0, 0.0, {1, 2, 0.5});
        const test::Run r = test::sh(eval_cmd("--json --align none --gt " + gt + " --est " + est));
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        const json j = json::parse(r.out);
        CHECK(j["pairs"] == poses);
        CHECK(j["ape"]["trans"]["mean"].get<double>() == doctest::Approx(std::sqrt(5.25)).epsilon(1e-9));
        CHECK(j["ape"]["trans"]["std"].get<double>() < 1e-8);
    }
    {
        // Rotated by 30 degrees about z (about the UTM origin, 5e6 m away), scaled by 0.5 and shifted:
        // Sim(3) alignment must undo it to well under a micrometre.
        const double yaw = 30 * std::numbers::pi / 180;
        const std::string est = moved_copy(dir, 0.5, yaw, {-300, 40, 7});
        const test::Run r = test::sh(eval_cmd("--json --align sim3 --gt " + gt + " --est " + est));
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        const json j = json::parse(r.out);
        CHECK(j["pairs"] == poses);
        CHECK(j["alignment"]["scale"].get<double>() == doctest::Approx(2.0).epsilon(1e-12));
        CHECK(j["alignment"]["rotation"][0][1].get<double>() ==
              doctest::Approx(std::sin(yaw)).epsilon(1e-12));
        CHECK(j["ape"]["trans"]["max"].get<double>() < 1e-6);
        // The rotation is undone to rounding (evo's acos of the trace would show ~1e-6 degrees).
        CHECK(j["ape"]["rot_deg"]["max"].get<double>() < 1e-9);
        const test::Run se3 = test::sh(eval_cmd("--json --align se3 --gt " + gt + " --est " + est));
        CHECK(json::parse(se3.out)["ape"]["trans"]["rmse"].get<double>() > 1.0); // the scale is not undone
    }
}

TEST_CASE("TUM stamps in nanoseconds are detected and give the same numbers as in seconds") {
    const std::string dir = test::temp_dir();
    const std::string gt = test::data_dir("tum/rgbd_dataset_freiburg2_desk/groundtruth.txt");
    const std::string est = test::data_dir("estimates/fr2_desk_ORB.txt");
    // The same file with each stamp "S.F" written as the integer S F000000000 (F padded to 9 digits).
    std::ifstream in(est);
    std::ofstream out(dir + "/ns.txt");
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        const std::size_t space = line.find(' '), dot = line.find('.');
        REQUIRE(dot < space);
        std::string fraction = line.substr(dot + 1, space - dot - 1);
        REQUIRE(fraction.size() <= 9);
        fraction.resize(9, '0');
        out << line.substr(0, dot) << fraction << line.substr(space) << "\n";
        ++lines;
    }
    out.close();
    REQUIRE(lines == 2893);
    const std::string args = " --json --rpe-delta 1 --rpe-unit m --gt " + gt + " --est ";
    const test::Run s = test::sh(eval_cmd(args + est)), n = test::sh(eval_cmd(args + dir + "/ns.txt"));
    INFO(n.err);
    REQUIRE(s.exit_code == 0);
    REQUIRE(n.exit_code == 0);
    json a = json::parse(s.out), b = json::parse(n.out);
    CHECK(b["pairs"] == 2174);
    a.erase("est");
    b.erase("est");
    CHECK(a["inputs"][1]["sha256"] != b["inputs"][1]["sha256"]); // other files, the same numbers
    a.erase("inputs");
    b.erase("inputs");
    CHECK(a == b);
}

TEST_CASE("per-frame CSV, table and --check") {
    const std::string dir = test::temp_dir();
    const std::string gt = test::data_dir("tum/rgbd_dataset_freiburg2_desk/groundtruth.txt");
    const std::string est = test::data_dir("estimates/fr2_desk_ORB.txt");
    const test::Run table =
        test::sh(eval_cmd("--gt " + gt + " --est " + est + " --per-frame " + dir + "/f.csv"));
    REQUIRE(table.exit_code == 0);
    CHECK(table.out.find("APE trans (m)") != std::string::npos);
    CHECK(table.out.find("failure       no") != std::string::npos);
    CHECK(table.err.find("warning: " + gt + ":10863: duplicate timestamp") != std::string::npos);
    std::istringstream csv(text_of(dir + "/f.csv"));
    std::string line;
    std::getline(csv, line);
    CHECK(line == "time,frame,ape,rpe,perturbation,compute_ms");
    std::size_t rows = 0, with_ape = 0;
    while (std::getline(csv, line)) {
        ++rows;
        std::vector<std::string> cells;
        std::stringstream ls(line);
        for (std::string c; std::getline(ls, c, ',');)
            cells.push_back(c);
        with_ape += cells.size() > 2 && !cells[2].empty();
        if (rows == 1) CHECK(cells[0] == "1311868164.363181000");
    }
    CHECK(rows == data_lines(est)); // one row per estimate
    CHECK(with_ape == 2174);        // the associated ones have an APE

    const std::string fail = "--json --fail-ape 0.02 --gt " + gt + " --est " + est;
    const test::Run soft = test::sh(eval_cmd(fail));
    CHECK(soft.exit_code == 0);
    const json j = json::parse(soft.out);
    CHECK(j["failure"]["failed"] == true);
    CHECK(j["failure"]["reason"].get<std::string>().find("--fail-ape 0.02 m") != std::string::npos);
    CHECK(test::sh(eval_cmd("--check " + fail)).exit_code == 1);
    CHECK(test::sh(eval_cmd("--check --fail-ape 1 --gt " + gt + " --est " + est)).exit_code == 0);
}

TEST_CASE("bad input: one clear line and a documented exit code") {
    const std::string dir = test::temp_dir();
    const std::string gt = test::data_dir("tum/rgbd_dataset_freiburg1_xyz/groundtruth.txt");
    std::ofstream(dir + "/bad.txt") << "# x\n1305031102.1 0 0 0 0 0 0 1\n1305031102.2 0 0 zero 0 0 0 1\n";
    std::ofstream(dir + "/late.txt")
        << "2000000000 0 0 0 0 0 0 1\n2000000001 1 0 0 0 0 0 1\n2000000002 0 1 0 0 0 0 1\n";
    const auto check = [&](const std::string& args, int code, const std::string& message) {
        const test::Run r = test::sh(eval_cmd(args));
        INFO(args << "\n" << r.err);
        CHECK(r.exit_code == code);
        CHECK(r.err.find("slam-eval: error: " + message) == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    };
    check("--gt " + gt + " --est " + dir + "/bad.txt", 1, dir + "/bad.txt:3: not a number: 'zero'");
    check(
        "--gt " + gt + " --est " + dir + "/late.txt", 1,
        "no pose pairs within --max-dt 0.010000 s: ground truth [1305031098.665900000, 1305031128.755500000] "
        "s, estimate [2000000000.000000000, 2000000002.000000000] s (no overlap in time, or a clock offset)");
    std::ofstream(dir + "/unsorted.txt") << "1305031102.2 0 0 0 0 0 0 1\n1305031102.1 0 0 0 0 0 0 1\n";
    check("--gt " + gt + " --est " + dir + "/unsorted.txt", 1,
          dir + "/unsorted.txt:2: timestamp earlier than on line 1 (unsorted)");
    std::ofstream(dir + "/quat.txt") << "1305031102.1 0 0 0 0 0 0 1\n1305031102.2 0 0 0 0 0 0.5 0.5\n";
    check("--gt " + gt + " --est " + dir + "/quat.txt", 1,
          dir + "/quat.txt:2: quaternion norm 0.707107 is not 1");
    check("--gt " + gt + " --est " + dir + "/missing.txt", 1, dir + "/missing.txt: cannot open");
    const std::string bags = test::data_dir("bags/");
    check("--gt " + gt + " --est bag:" + bags + "ROS_example.bag:/pose", 1,
          bags + "ROS_example.bag: no topic /pose (topics: ORB-SLAM, S-PTAM, groundtruth)");
    check("--gt " + gt + " --est bag:" + bags + "tf_example.bag:/tf@base_link", 1,
          bags + "tf_example.bag: topic /tf: no child frame base_link (child frames: base_footprint)");
    check("--gt " + gt + " --est bag:" + gt + ":/pose", 1, gt + ": not a readable ROS 1 bag");
    check("--gt " + gt + " --est bag:" + bags + "nav2_turtlebot.mcap:/tf", 1,
          bags + "nav2_turtlebot.mcap: not a readable ROS 1 bag");
    check("--gt " + gt + " --est bag:x.bag", 1, "bag:x.bag: expected bag:FILE:TOPIC");
    check("--gt " + gt + " --est " + gt + " --align affine", 2, "unknown alignment 'affine'");
    check("--gt " + gt + " --est " + gt + " --rpe-unit km", 2, "unknown --rpe-unit 'km'");
    check("--gt " + gt, 2, "file mode needs both --gt and --est");
    check("--gt " + gt + " --est " + gt + " --align-first 0", 2, "--align-first must be >= 1");
    check("--gt " + gt + " --est " + test::data_dir("estimates/KITTI_00_ORB.txt"), 1,
          test::data_dir("estimates/KITTI_00_ORB.txt") + " has no timestamps (KITTI): give --est-times");
    check("--gt " + gt + " --est " + test::data_dir("estimates/freiburg1_xyz-ORB_kf_mono.txt") +
              " --align sim3 --align-first 2",
          1, "too few pairs for an alignment: 2 (need 3)");
    const std::string pair = "--gt " + gt + " --est " + gt;
    check(pair + " --t-offset 0.1s", 2, "--t-offset '0.1s' is not a number of seconds");
    check(pair + " --t-start 1305031110 --t-end 1305031100", 2,
          "--t-start 1305031110 is after --t-end 1305031100");
    check(pair + " --t-start 1405031110", 1,
          "no ground-truth pose within --t-start/--t-end: ground truth [1305031098.665900000, "
          "1305031128.755500000] s");
    check(pair + " --project-to-plane zx", 2, "unknown plane 'zx' (xy, xz, yz)");
    check(pair + " --subtraj-lengths 10%,5", 2,
          "bad --subtraj-lengths '10%,5': metres or percentages, not both");
    check(pair + " --associate index --t-offset 1", 2, "--t-offset needs association by time");
    check(pair + " --gt " + gt, 2, "give one --est per --gt (2 --gt, 1 --est)");
    check(pair + " " + pair + " --per-frame x.csv", 2, "--per-frame, --check and --fail-* need a single");
    check(pair + " " + pair + " --gt-times a.txt", 2,
          "give --gt-times and --est-times once per --gt/--est pair");
}

TEST_CASE("--json records the new settings; several pairs give one result each") {
    const std::string gt = test::data_dir("tum/rgbd_dataset_freiburg2_desk/groundtruth.txt");
    const std::string est = test::data_dir("estimates/fr2_desk_ORB.txt");
    const std::string args = " --gt " + gt + " --est " + est;
    const test::Run r =
        test::sh(eval_cmd("--json --t-offset -0.002 --t-start 1311868170 --t-end 1311868190.25 "
                          "--align posyaw --align-first 5 --project-to-plane xy "
                          "--subtraj-lengths 10%,20%" +
                          args));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const json s = json::parse(r.out)["settings"];
    CHECK(s["t_offset"].get<double>() == -0.002);
    CHECK(s["t_start"] == "1311868170.000000000");
    CHECK(s["t_end"] == "1311868190.250000000");
    CHECK(s["alignment"] == "posyaw");
    CHECK(s["align_first"] == 5);
    CHECK(s["plane"] == "xy");
    CHECK(s["subtrajectory"]["fractions"] == json::array({0.1, 0.2}));
    CHECK(s["association"] == "nearest");
    CHECK(s["max_dt"].get<double>() == 0.01);
    const json d = json::parse(test::sh(eval_cmd("--json" + args)).out)["settings"];
    CHECK(d["t_offset"].get<double>() == 0);
    CHECK(d["t_start"].is_null());
    CHECK(d["plane"].is_null());
    CHECK(d["align_first"].is_null());
    CHECK(d["subtrajectory"].is_null());

    // Two pairs: each alone under "sequences" (the same numbers as a run of its own), no top-level APE.
    const test::Run two = test::sh(eval_cmd("--json" + args + args));
    INFO(two.err);
    REQUIRE(two.exit_code == 0);
    const json j = json::parse(two.out), one = json::parse(test::sh(eval_cmd("--json" + args)).out);
    REQUIRE(j["sequences"].size() == 2);
    CHECK(!j.contains("ape"));
    CHECK(j["sequences"][1]["est"] == est);
    CHECK(j["sequences"][1]["ape"] == one["ape"]);
    CHECK(j["sequences"][0]["rpe"] == one["rpe"]);
    const test::Run table = test::sh(eval_cmd(args + args));
    CHECK(std::count(table.out.begin(), table.out.end(), '\n') > 20);
    CHECK(table.out.find("estimate      " + est) != std::string::npos);
}
