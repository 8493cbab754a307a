// Hand-computed cases for the evo / KITTI devkit / rpg options: time offset and window, projection onto a
// plane, posyaw alignment, KITTI errors by speed and over several sequences, rpg sub-trajectory errors.
#include "eval/trajectory_eval.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <numbers>
#include <stdexcept>

using namespace slamfuse;
using namespace slamfuse::eval;
using geometry::Pose3;
using geometry::Trajectory;

namespace {

constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d rz(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}
Eigen::Matrix3d ry(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rx(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}

Pose3 pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
    Pose3 P = Pose3::Identity();
    P.linear() = R;
    P.translation() = t;
    return P;
}

Trajectory stamped(std::vector<std::int64_t> ms, std::size_t first_x = 0) {
    Trajectory t;
    for (std::size_t i = 0; i < ms.size(); ++i) {
        t.stamps_ns.push_back(ms[i] * 1'000'000);
        t.poses.push_back(pose(Eigen::Matrix3d::Identity(), {static_cast<double>(first_x + i), 0, 0}));
    }
    return t;
}

/// A straight drive along x, 1 m per frame, the estimate's x scaled by `scale`.
std::vector<Pose3> line(std::size_t n, double scale = 1) {
    std::vector<Pose3> p;
    for (std::size_t i = 0; i < n; ++i)
        p.push_back(pose(Eigen::Matrix3d::Identity(), {scale * static_cast<double>(i), 0, 0}));
    return p;
}

} // namespace

TEST_CASE("--t-offset is added to the estimate's stamps for pairing; the pairs keep their own stamps") {
    const Trajectory gt = stamped({0, 100, 200});
    const Trajectory est = stamped({1000, 1100, 1200});
    CHECK(associate(gt, est, {Association::Nearest, 0.01}).size() == 0);
    AssociateOptions o{Association::Nearest, 0.01};
    const Matched m = associate(gt, est, o, -1'000'000'000);
    REQUIRE(m.size() == 3);
    CHECK(m.stamp_ns == std::vector<std::int64_t>{1'000'000'000, 1'100'000'000, 1'200'000'000});
    CHECK(m.gt[2].translation().x() == 2);
    // Shifted to 40, 140, 240 ms: greedy takes the three 40 ms pairs; interpolation needs both neighbours
    // within 70 ms, which 240 (after the last ground truth) has not.
    o.max_dt = 0.07;
    for (auto method : {Association::Greedy, Association::Interpolate}) {
        o.method = method;
        CHECK(associate(gt, est, o, -960'000'000).size() == (method == Association::Greedy ? 3 : 2));
    }
}

TEST_CASE("--t-start/--t-end: absolute stamps, inclusive, on the ground truth") {
    const Trajectory gt = stamped({0, 100, 200, 300});
    const Trajectory w = within(gt, {100'000'000, 200'000'000});
    CHECK(w.stamps_ns == std::vector<std::int64_t>{100'000'000, 200'000'000});
    CHECK(w.poses[0].translation().x() == 1);
    CHECK(within(gt, {std::nullopt, 0}).size() == 1);
    CHECK(within(gt, {}).size() == 4);
    CHECK_THROWS_AS(within(gt, {200'000'000, 100'000'000}), std::invalid_argument);
    CHECK_THROWS_AS(within(gt, {400'000'000, std::nullopt}), std::runtime_error);
    Trajectory no_stamps;
    no_stamps.poses = line(3);
    CHECK_THROWS_AS(within(no_stamps, {0, std::nullopt}), std::runtime_error);
    // Estimates outside the window find no partner.
    TrajectoryConfig c;
    c.window.end_ns = 100'000'000;
    c.align.method = Alignment::None;
    CHECK(evaluate_trajectory(gt, stamped({0, 100, 200, 300}), c).matched.size() == 2);
}

TEST_CASE("projection onto a plane keeps the normal axis' Euler angle, as evo") {
    const double roll = 0.1, pitch = 0.2, yaw = 0.3;
    const Pose3 P = pose(rz(yaw) * ry(pitch) * rx(roll), {1, 2, 3});
    const Eigen::Vector3d e = euler_sxyz(P.linear());
    CHECK(e.isApprox(Eigen::Vector3d(roll, pitch, yaw), 1e-14));
    const Pose3 xy = project(P, Plane::XY), xz = project(P, Plane::XZ), yz = project(P, Plane::YZ);
    CHECK(xy.translation() == Eigen::Vector3d(1, 2, 0));
    CHECK(xz.translation() == Eigen::Vector3d(1, 0, 3));
    CHECK(yz.translation() == Eigen::Vector3d(0, 2, 3));
    CHECK(xy.linear().isApprox(rz(yaw), 1e-14));
    CHECK(xz.linear().isApprox(ry(pitch), 1e-14));
    CHECK(yz.linear().isApprox(rx(roll), 1e-14));
    // Gimbal lock (pitch 90 degrees): only roll - yaw is defined; transformations.py puts it in the roll.
    const Eigen::Matrix3d G = rz(0.1) * ry(kPi / 2) * rx(0.3);
    CHECK(euler_sxyz(G).isApprox(Eigen::Vector3d(0.2, kPi / 2, 0), 1e-12));
    CHECK(project(pose(G, {0, 0, 0}), Plane::XY).linear().isApprox(Eigen::Matrix3d::Identity()));
    CHECK(plane_from_string("xz") == Plane::XZ);
    CHECK_THROWS_AS(plane_from_string("zx"), std::invalid_argument);
}

TEST_CASE("posyaw alignment (rpg): yaw and translation, from all positions or from the first pose") {
    const double theta = 0.7;
    const Eigen::Vector3d t(1, -2, 3);
    std::vector<Pose3> gt, est;
    const std::vector<Eigen::Vector3d> points{{0, 0, 0}, {2, 1, 0.5}, {3, -1, 1}, {-1, 4, 0.2}, {5, 5, -1}};
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Matrix3d Rg = rz(0.2 * static_cast<double>(i)) * rx(0.05);
        gt.push_back(pose(Rg, points[i]));
        est.push_back(pose(rz(-theta) * Rg, rz(-theta) * (points[i] - t))); // gt = Rz(theta) est + t
    }
    for (long first : {-1L, 1L, 3L}) {
        INFO("first " << first);
        const geometry::Sim3 S = alignment(gt, est, {Alignment::PosYaw, first});
        CHECK(S.scale == 1);
        CHECK(S.rotation.isApprox(rz(theta), 1e-12));
        CHECK((S.translation - t).norm() < 1e-12);
    }
    // The closed form: theta = atan2(C01 - C10, C00 + C11) maximises tr(Rz(theta) C).
    const Eigen::Matrix3d C = rz(-0.4) * Eigen::Vector3d(2, 1, 3).asDiagonal();
    CHECK(best_yaw(C) == doctest::Approx(0.4));
    CHECK_THROWS_AS(best_yaw(Eigen::Matrix3d::Zero()), std::runtime_error);
    CHECK(alignment_from_string("posyaw") == Alignment::PosYaw);
    CHECK(std::isnan(alignment_spread(gt, est, {Alignment::PosYaw, -1})));
}

TEST_CASE("KITTI errors by speed (the devkit's 10 Hz frames) and over several sequences") {
    // 401 frames 1 m apart; the estimate 1 % too long. L = 100 m ends at f + 101 (the first d above
    // d_f + 100): 30 segments (f <= 290) of speed 100 / (0.1 x 102) = 9.80 m/s and t_err 101 / 100 %;
    // 200 m: 20 of 9.90 m/s, 1.005 %; 300 m: 10 of 9.93 m/s, 1.00333 %; 400 m: none.
    const std::vector<KittiSegment> a = kitti_segments(line(401), line(401, 1.01));
    REQUIRE(a.size() == 60);
    CHECK(a[0].speed == doctest::Approx(100 / 10.2).epsilon(1e-12));
    const KittiResult r = kitti_summary(a);
    const double expected = (30 * 1.01 + 20 * 1.005 + 10 * (301.0 / 300.0)) / 60;
    CHECK(r.t_err_pct == doctest::Approx(expected).epsilon(1e-12));
    REQUIRE(r.per_speed.size() == 12);
    for (const KittiSpeed& s : r.per_speed) {
        INFO(s.speed_mps);
        const bool in = s.speed_mps == 8 || s.speed_mps == 10; // |9.8..9.93 - bin| < 2
        CHECK(s.segments == (in ? 60u : 0u));
        if (in)
            CHECK(s.t_err_pct == doctest::Approx(expected).epsilon(1e-12));
        else
            CHECK(std::isnan(s.t_err_pct));
    }
    CHECK(r.per_length[3].segments == 0);
    // A second, 201-frame sequence adds 10 segments of 100 m at 1.01 %: the devkit averages all 70.
    std::vector<KittiSegment> both = a;
    const std::vector<KittiSegment> b = kitti_segments(line(201), line(201, 1.01));
    REQUIRE(b.size() == 10);
    both.insert(both.end(), b.begin(), b.end());
    CHECK(kitti_summary(both).t_err_pct == doctest::Approx((expected * 60 + 10 * 1.01) / 70).epsilon(1e-12));
    // Below 3 segments a speed bin has no value (the devkit writes none).
    const std::vector<KittiSegment> two(b.begin(), b.begin() + 2);
    CHECK(kitti_summary(two).per_speed[4].segments == 2);
    CHECK(std::isnan(kitti_summary(two).per_speed[4].t_err_pct));
}

TEST_CASE("rpg sub-trajectory errors: lengths, pairs within 20 %, scale, yaw in the world axes") {
    // 101 poses 1 m apart: 10 % of the 100 m path is 10 m; every start i <= 90 ends exactly at i + 10,
    // and i = 91 at 100 (9 m, within 20 % of 10); for 50 m, i <= 50 exactly and 51..59 at 100.
    const std::vector<Pose3> gt = line(101);
    const SubtrajectoryResult same = subtrajectory_errors(gt, line(101, 2.0), 100.0, 0.5, {});
    REQUIRE(same.lengths.size() == 5);
    CHECK(same.lengths[0].length == 10);
    CHECK(same.lengths[4].length == 50);
    CHECK(same.lengths[0].pairs == 92);
    CHECK(same.lengths[4].pairs == 60);
    CHECK(same.lengths[0].trans.max < 1e-12); // twice as long, scaled by 0.5: no error
    // The estimate turns 0.01 rad about z per metre, the ground truth never: over 10 m the error is a
    // yaw of 0.1 rad about gravity (0.09 for the last pair, 91 to 100), no tilt; 11 m instead of 10 when
    // the start is the first pose.
    std::vector<Pose3> est;
    for (std::size_t i = 0; i <= 100; ++i)
        est.push_back(pose(rz(0.01 * static_cast<double>(i)), {1.1 * static_cast<double>(i), 0, 0}));
    SubtrajectoryOptions o;
    o.lengths_m = {10};
    const SubtrajectoryResult r = subtrajectory_errors(gt, est, 100.0, 1.0, o);
    REQUIRE(r.lengths.size() == 1);
    const SubtrajectoryLength& l = r.lengths[0];
    CHECK(l.pairs == 92);
    CHECK(l.yaw_deg.min == doctest::Approx(0.09 * 180 / kPi).epsilon(1e-12));
    CHECK(l.yaw_deg.max == doctest::Approx(0.1 * 180 / kPi).epsilon(1e-12));
    const double mean_deg = (91 * 0.1 + 0.09) / 92 * 180 / kPi;
    CHECK(l.rot_deg.mean == doctest::Approx(mean_deg).epsilon(1e-12));
    CHECK(l.gravity_deg.max < 1e-12);
    CHECK(l.rot_deg_per_m.mean == doctest::Approx(mean_deg / 10).epsilon(1e-12));
    CHECK(l.trans.min == doctest::Approx(1.0).epsilon(1e-12)); // start 0: |(11, 0, 0) - (10, 0, 0)|
    // A length with fewer than 2 sub-trajectories gives none (rpg: "Too few samples"): of 124 m only the
    // start 0 ends within 24.8 m (at 100 m, 24 short).
    o.lengths_m = {124};
    CHECK(subtrajectory_errors(gt, est, 100.0, 1.0, o).lengths[0].pairs == 0);
    // The list option.
    CHECK(parse_subtrajectory_lengths("10%,20%").fractions == std::vector<double>{0.1, 0.2});
    CHECK(parse_subtrajectory_lengths("5,10.5").lengths_m == std::vector<double>{5, 10.5});
    for (const char* bad : {"", "10%,5", "0", "120%", "5,,6", "x"})
        CHECK_THROWS_AS(parse_subtrajectory_lengths(bad), std::invalid_argument);
}
