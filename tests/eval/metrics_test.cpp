// Hand-computed cases for statistics, association, alignment, APE, RPE, KITTI, timing and failure.
#include "eval/summary.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>
#include <numbers>

using namespace slamfuse;
using namespace slamfuse::eval;
using geometry::make_pose;
using geometry::Pose3;
using geometry::Trajectory;

namespace {

Pose3 at(double x, double y = 0, double z = 0, double yaw = 0) {
    return make_pose({x, y, z}, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
}

Trajectory traj(std::vector<std::int64_t> ms, std::vector<Pose3> poses) {
    Trajectory t;
    for (auto m : ms)
        t.stamps_ns.push_back(m * 1'000'000);
    t.poses = std::move(poses);
    return t;
}

} // namespace

TEST_CASE("statistics as evo: population std, median of the middle two") {
    const Statistics s = statistics({4, 1, 3, 2});
    CHECK(s.n == 4);
    CHECK(s.sse == 30);
    CHECK(s.rmse == doctest::Approx(std::sqrt(7.5)));
    CHECK(s.mean == 2.5);
    CHECK(s.median == 2.5);
    CHECK(s.std == doctest::Approx(std::sqrt(1.25)));
    CHECK(s.min == 1);
    CHECK(s.max == 4);
    CHECK(std::isnan(statistics({}).rmse));
    CHECK(percentile({1, 2, 3, 4, 10}, 95) == doctest::Approx(8.8)); // rank 3.8: 4 + 0.8 * 6
}

TEST_CASE("nearest is evo's (not one-to-one), greedy is associate.py's (one-to-one)") {
    const Trajectory gt = traj({0, 100}, {at(0), at(1)});
    const Trajectory est = traj({40, 45}, {at(0), at(0)});
    const Matched n = associate(gt, est, {Association::Nearest, 0.06});
    REQUIRE(n.size() == 2);
    CHECK(n.gt[0].translation().x() == 0);
    CHECK(n.gt[1].translation().x() == 0); // both estimates take ground truth 0 (40 and 45 < 55, 60)
    const Matched g = associate(gt, est, {Association::Greedy, 0.06});
    REQUIRE(g.size() == 2);
    CHECK(g.gt[0].translation().x() == 0); // |dt| 40 first, then 45 finds gt 0 taken, then 55: gt 100
    CHECK(g.gt[1].translation().x() == 1);
    CHECK(g.est_index == std::vector<std::size_t>{0, 1});
    // Greedy's limit is strict as in associate.py; nearest's is inclusive as in evo.
    CHECK(associate(gt, traj({40}, {at(0)}), {Association::Greedy, 0.04}).size() == 0);
    CHECK(associate(gt, traj({40}, {at(0)}), {Association::Nearest, 0.04}).size() == 1);
    CHECK(associate(gt, traj({40}, {at(0)}), {Association::Nearest, 0.039}).size() == 0);
    // A tie goes to the earlier stamp.
    CHECK(associate(gt, traj({50}, {at(0)}), {Association::Nearest, 0.05}).gt[0].translation().x() == 0);
}

TEST_CASE("interpolation: lerp and slerp at the estimate's stamp, within max_dt on both sides") {
    const Trajectory gt = traj({0, 1000}, {at(0, 0, 0, 0), at(1, 0, 0, std::numbers::pi / 2)});
    const Matched m =
        associate(gt, traj({250, 1000, 1500}, {at(0), at(0), at(0)}), {Association::Interpolate, 1.0});
    REQUIRE(m.size() == 2); // 1500 is after the ground truth ends
    CHECK(m.gt[0].translation().isApprox(Eigen::Vector3d(0.25, 0, 0)));
    CHECK(geometry::rotation_angle(m.gt[0]) == doctest::Approx(std::numbers::pi / 8));
    CHECK(m.gt[1].translation().x() == 1); // exact stamp
    CHECK(associate(gt, traj({250}, {at(0)}), {Association::Interpolate, 0.7}).size() ==
          0); // 750 ms to the next
}

TEST_CASE("trajectories without stamps pair by index, and must be the same length") {
    Trajectory a, b;
    a.poses = {at(0), at(1)};
    b.poses = {at(0)};
    CHECK_THROWS_WITH(associate(a, b, {}), doctest::Contains("1 vs 2"));
    b.poses.push_back(at(2));
    CHECK(associate(a, b, {}).size() == 2);
    Trajectory c = traj({0, 1}, {at(0), at(1)});
    c.source = "c.txt";
    b.source = "b.txt";
    CHECK_THROWS_WITH(associate(c, b, {}), "b.txt has no timestamps (KITTI): give --est-times");
}

TEST_CASE("Umeyama recovers a known similarity") {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d t(1, -2, 3);
    std::vector<Eigen::Vector3d> src{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}}, dst;
    for (const auto& p : src)
        dst.push_back(2.5 * R * p + t);
    const geometry::Sim3 S = umeyama(src, dst, true);
    CHECK(S.scale == doctest::Approx(2.5));
    CHECK(S.rotation.isApprox(R, 1e-12));
    CHECK(S.translation.isApprox(t, 1e-12));
    const geometry::Sim3 E = umeyama(src, dst, false);
    CHECK(E.scale == 1);
    CHECK(E.rotation.isApprox(R, 1e-12)); // rotation does not depend on the scale
    CHECK_THROWS_WITH(umeyama({{0, 0, 0}, {1, 1, 1}}, {{0, 0, 0}, {1, 1, 1}}, false),
                      "too few pairs for an alignment: 2 (need 3)");
    CHECK_THROWS_WITH(umeyama({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, false),
                      doctest::Contains("degenerate"));
}

TEST_CASE("alignment methods") {
    const std::vector<Pose3> gt{at(1, 1, 0, 0.5), at(2, 1, 0), at(1, 3, 0), at(1, 1, 4)};
    std::vector<Pose3> est;
    for (const auto& G : gt)
        est.push_back(make_pose(0.5 * G.translation(), Eigen::Quaterniond(G.linear())));
    CHECK(alignment(gt, est, {Alignment::Sim3}).scale == doctest::Approx(2));
    const geometry::Sim3 sc = alignment(gt, est, {Alignment::Scale});
    CHECK(sc.scale == doctest::Approx(2));
    CHECK(sc.rotation == Eigen::Matrix3d::Identity());
    CHECK(sc.translation == Eigen::Vector3d::Zero());
    const geometry::Sim3 o = alignment(gt, est, {Alignment::Origin});
    CHECK(geometry::apply(o, est[0]).isApprox(gt[0]));
    CHECK(alignment(gt, est, {Alignment::None}).scale == 1);
}

TEST_CASE("rotation angle: atan2(sin, cos), exact near 0 and pi where acos of the trace is not") {
    const auto R = [](double a) {
        return Eigen::AngleAxisd(a, Eigen::Vector3d(1, -2, 2) / 3).toRotationMatrix();
    };
    CHECK(geometry::rotation_angle(Eigen::Matrix3d::Identity()) == 0);
    CHECK(geometry::rotation_angle(R(1e-12)) == doctest::Approx(1e-12).epsilon(1e-9));
    CHECK(geometry::rotation_angle(R(3e-9)) == doctest::Approx(3e-9).epsilon(1e-9));
    // acos((tr R - 1) / 2) cannot tell it from 0: cos = 1 - 5e-25 rounds to 1.
    CHECK(std::acos(std::min(1.0, 0.5 * (R(1e-12).trace() - 1))) == 0);
    for (double a : {0.25, 1.0, 2.0, 3.0})
        CHECK(geometry::rotation_angle(R(a)) == doctest::Approx(a).epsilon(1e-14));
    CHECK(geometry::rotation_angle(R(std::numbers::pi - 1e-9)) ==
          doctest::Approx(std::numbers::pi - 1e-9).epsilon(1e-15));
    CHECK(geometry::rotation_angle(R(std::numbers::pi)) == doctest::Approx(std::numbers::pi).epsilon(1e-15));
}

TEST_CASE("a nearly collinear path is flagged: spread s2 / s1 of the centred positions") {
    // x = 0..3 with y = e, -e, -e, e: centred x = -1.5, -0.5, 0.5, 1.5 (sum x^2 = 5), sum y^2 = 4 e^2 and
    // sum x y = 0, so s1 = sqrt(5), s2 = 2 e: spread 2 e / sqrt(5).
    const auto line = [](double e) { return std::vector<Pose3>{at(0, e), at(1, -e), at(2, -e), at(3, e)}; };
    std::vector<Eigen::Vector3d> points;
    for (const Pose3& P : line(0.01))
        points.push_back(P.translation());
    CHECK(line_spread(points) == doctest::Approx(0.02 / std::sqrt(5.0)).epsilon(1e-12));
    CHECK(line_spread({{1, 2, 3}, {1, 2, 3}}) == 0);

    const auto eval_line = [&](double e, Alignment method) {
        TrajectoryConfig c;
        c.align.method = method;
        const std::vector<Pose3> g = line(e);
        std::vector<Pose3> est;
        for (const Pose3& P : g)
            est.push_back(at(10, 0, 0, 0.3) * P); // the same path elsewhere
        return evaluate_trajectory(traj({0, 100, 200, 300}, g), traj({0, 100, 200, 300}, est), c);
    };
    const TrajectoryResult flat = eval_line(0.01, Alignment::Se3); // spread 0.0089 < 0.01
    CHECK(flat.alignment_degenerate);
    CHECK(flat.alignment_spread == doctest::Approx(0.02 / std::sqrt(5.0)).epsilon(1e-9));
    REQUIRE(flat.warnings.size() == 1);
    CHECK(flat.warnings[0].find("nearly collinear path (spread 0.00894 < 0.01): the se3 alignment's "
                                "rotation about the path axis is undetermined") == 0);
    const TrajectoryResult wide = eval_line(0.02, Alignment::Sim3); // spread 0.0179
    CHECK_FALSE(wide.alignment_degenerate);
    CHECK(wide.warnings.empty());
    const TrajectoryResult origin = eval_line(0.01, Alignment::Origin); // no rotation estimated
    CHECK(std::isnan(origin.alignment_spread));
    CHECK_FALSE(origin.alignment_degenerate);
    CHECK(origin.warnings.empty());
}

TEST_CASE("APE and RPE by hand") {
    // Ground truth: 1 m steps along x. Estimate: 1.1 m steps, and 0.1 m to the side.
    std::vector<Pose3> gt, est;
    for (int i = 0; i < 5; ++i)
        gt.push_back(at(i)), est.push_back(at(1.1 * i, 0.1));
    const PoseErrors a = absolute_errors(gt, est);
    CHECK(a.trans[0] == doctest::Approx(0.1));
    CHECK(a.trans[4] == doctest::Approx(std::hypot(0.4, 0.1)));
    const PoseErrors r = relative_errors(gt, est, rpe_pairs(est, {}, {1, DeltaUnit::Frames}));
    REQUIRE(r.trans.size() == 4);
    for (double e : r.trans)
        CHECK(e == doctest::Approx(0.1));
    // Rotation: the estimate turns 2 degrees a step more than the ground truth.
    std::vector<Pose3> turning;
    for (int i = 0; i < 3; ++i)
        turning.push_back(at(i, 0, 0, i * 2 * std::numbers::pi / 180));
    const PoseErrors rr = relative_errors(gt, turning, {{0, 1}, {1, 2}});
    CHECK(rr.rot_deg[0] == doctest::Approx(2));
    CHECK(rr.rot_deg[1] == doctest::Approx(2));
    CHECK(absolute_errors(gt, turning).rot_deg[2] == doctest::Approx(4));
}

TEST_CASE("RPE pairs: frames, and evo's path filters in metres") {
    std::vector<Pose3> p;
    for (int i = 0; i < 6; ++i)
        p.push_back(at(0.35 * i)); // path 0, .35, .7, 1.05, 1.4, 1.75
    CHECK(rpe_pairs(p, {}, {2, DeltaUnit::Frames}) == IndexPairs{{0, 2}, {2, 4}});
    CHECK(rpe_pairs(p, {}, {2, DeltaUnit::Frames, true}) == IndexPairs{{0, 2}, {1, 3}, {2, 4}, {3, 5}});
    CHECK(rpe_pairs(p, {}, {1, DeltaUnit::Metres, true}) == IndexPairs{{0, 3}, {1, 4}, {2, 5}});
    // Consecutive: ids where the path since the last id reaches 0.7 m: 2, 4; pairs (2, 4).
    CHECK(rpe_pairs(p, {}, {0.7, DeltaUnit::Metres}) == IndexPairs{{2, 4}});
    const std::vector<std::int64_t> stamps{0,           100'000'000, 200'000'000,
                                           300'000'000, 400'000'000, 500'000'000};
    CHECK(rpe_pairs(p, stamps, {0.2, DeltaUnit::Seconds, true}) ==
          IndexPairs{{0, 2}, {1, 3}, {2, 4}, {3, 5}});
    CHECK_THROWS_AS(rpe_pairs(p, {}, {1.5, DeltaUnit::Frames}), std::invalid_argument);
}

TEST_CASE("KITTI segment errors by hand: 1 % too long") {
    // 201 poses 1 m apart; the estimate steps 1.01 m. Segments of 100 m end at the first frame more than
    // 100 m on (101 m), so t_err = 0.01 * 101 / 100; only first frames 0..90 have one; no 200 m segment.
    std::vector<Pose3> gt, est;
    for (int i = 0; i <= 200; ++i)
        gt.push_back(at(i)), est.push_back(at(1.01 * i));
    const KittiResult k = kitti_segment_errors(gt, est);
    CHECK(k.segments == 10);
    CHECK(k.t_err_pct == doctest::Approx(1.01));
    CHECK(k.r_err_deg_per_100m == doctest::Approx(0));
    CHECK(k.per_length[0].segments == 10);
    CHECK(k.per_length[1].segments == 0);
    CHECK(std::isnan(k.per_length[1].t_err_pct));
}

TEST_CASE("timing summary and failure detection") {
    const TimingSummary t = timing_summary({1, 2, 3, 4, 10});
    CHECK(t.mean_ms == 4);
    CHECK(t.median_ms == 3);
    CHECK(t.p95_ms == doctest::Approx(8.8));
    CHECK(t.max_ms == 10);
    CHECK(t.total_s == doctest::Approx(0.02));
    CHECK(t.fps == doctest::Approx(250));

    std::vector<FrameRow> rows(6);
    std::vector<Pose3> est;
    for (std::uint64_t i = 0; i < 6; ++i)
        rows[i].frame = 10 + i, rows[i].ape = 0.1 * double(i);
    est = {at(0), at(1), at(2), at(2), at(2), at(3)};
    CHECK_FALSE(detect_failure(rows, est, {}, {}).failed);
    FailureCriteria c;
    c.ape = 0.25;
    FailureResult f = detect_failure(rows, est, {}, c);
    CHECK(f.failed);
    CHECK(*f.first_frame == 13);
    CHECK(f.reason.find("ape 0.3 m > --fail-ape 0.25 m at frame 13") == 0);
    c = {};
    c.stuck = 3;
    f = detect_failure(rows, est, {}, c);
    CHECK(*f.first_frame == 12); // frames 12, 13, 14 hold the same pose
    c.stuck = 4;
    CHECK_FALSE(detect_failure(rows, est, {}, c).failed);
    f = detect_failure(rows, est, {{11, 0, "crashed", "segfault"}}, {});
    CHECK(f.reason == "event crashed at frame 11: segfault");
    CHECK_FALSE(detect_failure(rows, est, {{11, 0, "keyframe", ""}}, {}).failed);
    c = {};
    c.ape = 0.25;
    CHECK(*detect_failure(rows, est, {{11, 0, "tracking-lost", ""}}, c).first_frame ==
          11); // the earliest wins
}

TEST_CASE("failure detection: an algorithm that did not start fails with slam-run's reason, at no frame") {
    const std::string why = "did not start: adapter 'false' exited with status 1 before its handshake";
    FailureCriteria c;
    c.events = false; // whatever the criteria
    const FailureResult f = detect_failure({}, {}, {{3, 0, "error", why}}, c);
    CHECK(f.failed);
    CHECK(f.reason == why);
    CHECK_FALSE(f.first_frame.has_value());
}
