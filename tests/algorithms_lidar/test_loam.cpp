// loam: its pieces against hand-computed values (curvature of hand-made rings, unreliable points, features
// of a square room, line and plane fits, residuals and their Jacobians against finite differences, the
// registration of a synthetic scene with a known offset), then end to end on the 40-frame KITTI raw slice
// (issue 6's ATE targets, OXTS ground truth), on a damaged copy of it, and on synthetic sequences against the
// generator's exact trajectory.
#include "kitti_slice.hpp"
#include "support.hpp"

#include "algorithms/lidar/loam/features.hpp"
#include "algorithms/lidar/loam/registration.hpp"
#include "algorithms/lidar/loam/residuals.hpp"
#include "algorithms/lidar/loam/rings.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace slamfuse::algorithms::lidar;
using namespace slamfuse::algorithms::loam;
using slamfuse::geometry::se3_exp;
using slamfuse::geometry::Vector6d;
using slamfuse::test::ate;
using slamfuse::test::bin;
using slamfuse::test::check_damaged_slice;
using slamfuse::test::check_kitti_targets;
using slamfuse::test::evaluate;
using slamfuse::test::run_algorithm;
using slamfuse::test::sh;

namespace {

std::vector<std::size_t> in_order(std::size_t n) {
    std::vector<std::size_t> line(n);
    for (std::size_t i = 0; i < n; ++i)
        line[i] = i;
    return line;
}

/// Finite-difference Jacobian of f(exp(dx) T p) with respect to dx, central differences.
template <int Rows, class F> Eigen::Matrix<double, Rows, 6> numeric_jacobian(F f, const Eigen::Vector3d& p) {
    Eigen::Matrix<double, Rows, 6> J;
    const double h = 1e-6;
    for (int k = 0; k < 6; ++k) {
        Vector6d d = Vector6d::Zero();
        d(k) = h;
        J.col(k) = (f(se3_exp(d) * p) - f(se3_exp(-d) * p)) / (2 * h);
    }
    return J;
}

} // namespace

TEST_CASE("loam curvature: a straight line is 0, a right-angle corner and a circle as computed by hand") {
    // 11 points on the line x = 10: every difference sums to zero.
    std::vector<Eigen::Vector3d> line_points;
    for (int k = -5; k <= 5; ++k)
        line_points.emplace_back(10, 0.1 * k, 0);
    const std::vector<double> flat = curvatures(line_points, in_order(11));
    CHECK(std::isnan(flat[0]));
    CHECK(std::isnan(flat[10]));
    CHECK(flat[5] == doctest::Approx(0).epsilon(1e-12));

    // Unevenly spaced points on the same line (some dropped): still straight, c = 0 (the sum along the line,
    // -0.75 m here, is no curvature).
    std::vector<Eigen::Vector3d> uneven;
    for (double y : {-0.7, -0.5, -0.4, -0.2, -0.1, 0.0, 0.1, 0.15, 0.2, 0.3, 0.35})
        uneven.emplace_back(10, y, 0);
    CHECK(curvatures(uneven, in_order(11))[5] == doctest::Approx(0).epsilon(1e-12));

    // A corner at (10, 0, 0): 5 points at (10, -0.1 m) before it, 5 at (10 - 0.1 m, 0) after it. The sum of
    // differences is (-1.5, -1.5, 0), |.| = 1.5 sqrt 2, over |S| |p| = 10 * 10.
    std::vector<Eigen::Vector3d> corner;
    for (int m = 5; m >= 1; --m)
        corner.emplace_back(10, -0.1 * m, 0);
    corner.emplace_back(10, 0, 0);
    for (int m = 1; m <= 5; ++m)
        corner.emplace_back(10 - 0.1 * m, 0, 0);
    CHECK(curvatures(corner, in_order(11))[5] == doctest::Approx(1.5 * std::sqrt(2.0) / 100).epsilon(1e-12));

    // A circle of radius r, azimuth step a: the sum is radial, 2 r sum_j (cos(j a) - 1); c = |sum| / (10 r).
    const double r = 7, a = 0.01;
    std::vector<Eigen::Vector3d> circle;
    for (int k = 0; k < 11; ++k)
        circle.emplace_back(r * std::cos(k * a), r * std::sin(k * a), 0);
    double expected = 0;
    for (int j = 1; j <= 5; ++j)
        expected += 2 * r * (1 - std::cos(j * a));
    CHECK(curvatures(circle, in_order(11))[5] == doctest::Approx(expected / (10 * r)).epsilon(1e-9));
}

TEST_CASE("loam unreliable points: the occluded side of a depth step and surfaces parallel to the beam") {
    FeatureConfig config;
    // 10 points at 5 m then 10 points at 10 m, 0.2 degrees apart in azimuth: the far side is occluded.
    std::vector<Eigen::Vector3d> step;
    for (int k = 0; k < 20; ++k) {
        const double az = k * 0.2 * M_PI / 180, range = k < 10 ? 5 : 10;
        step.emplace_back(range * std::cos(az), range * std::sin(az), 0);
    }
    const std::vector<bool> bad = unreliable(step, in_order(20), config);
    for (int k = 0; k < 20; ++k) {
        CAPTURE(k);
        CHECK(bad[static_cast<std::size_t>(k)] == (k >= 10 && k < 15));
    }
    // Points 0.5 m apart at 10 m (a surface seen at a grazing angle): both neighbours farther than 1.5% of
    // the range, every interior point unreliable.
    std::vector<Eigen::Vector3d> grazing;
    for (int k = 0; k < 8; ++k)
        grazing.emplace_back(10 + 0.5 * k, 0.01 * k, 0);
    const std::vector<bool> g = unreliable(grazing, in_order(8), config);
    for (std::size_t k = 1; k + 1 < 8; ++k)
        CHECK(g[k]);
}

TEST_CASE("loam features of one ring in a square room: the four corners are edges, the walls planes") {
    // The sensor at the centre of a 20 m x 20 m room, one ring in the horizontal plane, 0.1 degree steps
    // starting at -180 degrees: the corners (at +-45 and +-135 degrees) fall exactly on samples.
    std::vector<Eigen::Vector3d> points;
    for (int k = 0; k < 3600; ++k) {
        const double az = -M_PI + k * 0.1 * M_PI / 180;
        const Eigen::Vector3d u(std::cos(az), std::sin(az), 0);
        points.push_back(u * (10 / std::max(std::abs(u.x()), std::abs(u.y()))));
    }
    const std::vector<Eigen::Vector3d> corners = {{10, 10, 0}, {-10, 10, 0}, {-10, -10, 0}, {10, -10, 0}};
    const std::vector<std::uint16_t> rings(points.size(), 0);
    // At 0.1 degree steps a right-angle corner 14 m away has c of about 0.0037 (below the KITTI default,
    // which keeps depth steps and poles); the walls' c is exactly 0.
    FeatureConfig config;
    config.edge_threshold = 0.001;
    config.plane_threshold = 0.0005;
    const Features f = extract_features(points, ring_lines(points, rings), config);
    REQUIRE(f.edges.size() == 4);
    for (const Eigen::Vector3d& corner : corners) {
        double nearest = 1e9;
        for (const Eigen::Vector3d& e : f.edges)
            nearest = std::min(nearest, (e - corner).norm());
        CHECK(nearest < 1e-9);
    }
    // Planar points: on a wall, and never within 5 samples (~0.1 m at 14 m) of a corner.
    CHECK(f.planes.size() > 100);
    for (const Eigen::Vector3d& p : f.planes) {
        CHECK(std::max(std::abs(p.x()), std::abs(p.y())) == doctest::Approx(10).epsilon(1e-9));
        for (const Eigen::Vector3d& corner : corners)
            CHECK((p - corner).norm() > 0.1);
    }
}

TEST_CASE("loam rings: the ring field, evenly spaced beams from the sensor description, or clustering") {
    Scan scan;
    // 16 beams from -15 to +15 degrees (2 degrees apart), 3 points each at different ranges and azimuths.
    for (int b = 0; b < 16; ++b)
        for (int k = 0; k < 3; ++k) {
            const double e = (-15 + 2 * b) * M_PI / 180, az = k * 2.0, range = 5 + 10 * k;
            scan.points.emplace_back(range * std::cos(e) * std::cos(az), range * std::cos(e) * std::sin(az),
                                     range * std::sin(e));
            scan.rings.push_back(0);
        }
    const std::vector<std::uint16_t> by_fov = assign_rings(scan, {16, 15, -15});
    const std::vector<std::uint16_t> clustered = assign_rings(scan, {});
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
        CHECK(by_fov[i] == i / 3);
        CHECK(clustered[i] == i / 3);
    }
    scan.rings[4] = 9; // a ring field wins over both
    CHECK(assign_rings(scan, {16, 15, -15})[4] == 9);
}

TEST_CASE("loam line and plane fits accept line- and plane-like neighbours only") {
    const std::vector<Eigen::Vector3d> on_line = {
        {1, 2, 0}, {1, 2, 0.3}, {1.01, 2, 0.6}, {1, 2.01, 0.9}, {1, 2, 1.2}};
    const std::optional<Line> line = fit_line(on_line, 3.0);
    REQUIRE(line);
    CHECK(std::abs(line->direction.z()) == doctest::Approx(1).epsilon(1e-3));
    CHECK((line->point - Eigen::Vector3d(1.002, 2.002, 0.6)).norm() < 1e-9); // the centroid
    const std::vector<Eigen::Vector3d> square = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
    CHECK_FALSE(fit_line(square, 3.0)); // l2 = l1: no direction stands out

    const std::optional<Plane> plane = fit_plane(square, 0.2);
    REQUIRE(plane);
    CHECK(std::abs(plane->normal.z()) == doctest::Approx(1));
    CHECK(plane->d == doctest::Approx(0).epsilon(1e-12));
    std::vector<Eigen::Vector3d> bent = square;
    bent[4].z() = 0.6; // the plane through the 5 is 0.12 from the corners, 0.48 from this one
    CHECK_FALSE(fit_plane(bent, 0.2));
    const std::vector<Eigen::Vector3d> collinear = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}};
    CHECK_FALSE(fit_plane(collinear, 0.2));
}

TEST_CASE(
    "loam residuals: point-to-line and point-to-plane values and Jacobians against finite differences") {
    const Line line{{0, 0, 1}, {0, 0, 1}}; // the z axis
    Eigen::Matrix<double, 3, 6> Jl;
    const Eigen::Vector3d q(3, 4, 7);
    const Eigen::Vector3d el = line_residual(line, q, &Jl);
    CHECK((el - Eigen::Vector3d(3, 4, 0)).norm() < 1e-12); // 5 m from the axis
    const Line slanted{{1, -2, 0.5}, Eigen::Vector3d(1, 2, 2).normalized()};
    line_residual(slanted, q, &Jl);
    const auto fl = [&](const Eigen::Vector3d& x) { return line_residual(slanted, x, nullptr); };
    CHECK((Jl - numeric_jacobian<3>(fl, q)).norm() < 1e-6);

    const Plane plane{Eigen::Vector3d(0, 0, 1), -2}; // z = 2
    Eigen::Matrix<double, 1, 6> Jp;
    CHECK(plane_residual(plane, Eigen::Vector3d(1, 2, 5), &Jp) == doctest::Approx(3));
    const Plane tilted{Eigen::Vector3d(1, -1, 2).normalized(), 0.7};
    plane_residual(tilted, q, &Jp);
    const auto fp = [&](const Eigen::Vector3d& x) {
        return Eigen::Matrix<double, 1, 1>(plane_residual(tilted, x, nullptr));
    };
    CHECK((Jp - numeric_jacobian<1>(fp, q)).norm() < 1e-6);
}

TEST_CASE("loam registration recovers a known offset in a synthetic room") {
    // A 16 m x 12 m room: floor z = 0, walls x = +-8, y = +-6 (planar points on a 0.25 m grid), and edge
    // points on the 4 vertical corners and 2 poles (every 0.1 m up to 3 m). The map holds the room in world
    // coordinates; the scan is the same room seen from T_true (sampled half a step off the map's samples).
    auto room = [](double offset) {
        Features f;
        for (double a = -8 + offset; a <= 8; a += 0.25)
            for (double b = -6 + offset; b <= 6; b += 0.25)
                f.planes.emplace_back(a, b, 0);
        for (double h = offset; h <= 3; h += 0.25) {
            for (double a = -8 + offset; a <= 8; a += 0.25)
                f.planes.emplace_back(a, -6, h), f.planes.emplace_back(a, 6, h);
            for (double b = -6 + offset; b <= 6; b += 0.25)
                f.planes.emplace_back(-8, b, h), f.planes.emplace_back(8, b, h);
        }
        for (double h = offset / 2; h <= 3; h += 0.1)
            for (const Eigen::Vector2d& xy :
                 {Eigen::Vector2d(8, 6), Eigen::Vector2d(-8, 6), Eigen::Vector2d(-8, -6),
                  Eigen::Vector2d(8, -6), Eigen::Vector2d(2, 1), Eigen::Vector2d(-3, -2)})
                f.edges.emplace_back(xy.x(), xy.y(), h);
        return f;
    };
    const Features world = room(0);
    FeatureMap edges(0.05, 1.0, 100), planes(0.1, 1.0, 100);
    edges.update(world.edges, Eigen::Vector3d::Zero());
    planes.update(world.planes, Eigen::Vector3d::Zero());

    Eigen::Isometry3d T_true = Eigen::Isometry3d::Identity();
    T_true.linear() = (Eigen::AngleAxisd(3 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(1 * M_PI / 180, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
    T_true.translation() = Eigen::Vector3d(0.3, -0.2, 0.05);
    const Features seen = room(0.125);
    Features scan;
    for (const Eigen::Vector3d& p : seen.edges)
        scan.edges.push_back(T_true.inverse() * p);
    for (const Eigen::Vector3d& p : seen.planes)
        scan.planes.push_back(T_true.inverse() * p);

    const RegistrationResult r =
        register_features(scan, edges, planes, Eigen::Isometry3d::Identity(), RegistrationSettings{});
    const Eigen::Isometry3d error = T_true.inverse() * r.pose;
    MESSAGE("registration error " << error.translation().norm() << " m, "
                                  << Eigen::AngleAxisd(error.linear()).angle() * 180 / M_PI << " deg after "
                                  << r.iterations << " iterations");
    CHECK(r.converged);
    CHECK(error.translation().norm() < 0.01);
    CHECK(Eigen::AngleAxisd(error.linear()).angle() * 180 / M_PI < 0.05);
    CHECK(r.plane_matches > scan.planes.size() * 9 / 10);
    CHECK(r.edge_matches > scan.edges.size() / 2);
}

TEST_CASE("loam meets the issue's ATE targets on the KITTI raw slice") {
    check_kitti_targets("loam");
}

TEST_CASE("loam meets the targets with rings from the elevation instead of the ring field") {
    // The HDL-64E's unevenly spaced lasers quantised to 64 even steps of the described fov (+2 .. -24.9).
    check_kitti_targets("loam --param rings=elevation");
}

TEST_CASE("loam reports damaged scans lost and carries on") {
    check_damaged_slice("loam");
}

TEST_CASE("loam degrades on a KITTI slice with 90% of the points dropped instead of losing it") {
    // ~12 000 points a scan left: the map is so sparse that most features have fewer than 5 map points
    // within LOAM's 1 m. Before the second try at 2 m, slam-fuzz's 90% dropout of the slice lost every scan
    // after the first (every pose at the origin); an estimate that tracks stays within a metre over the
    // 45 m drive.
    const std::string thinned = slamfuse::test::temp_dir() + "/dropout90.slam";
    slamfuse::test::rewrite(slamfuse::test::kitti_stream(), thinned,
                            [](std::uint64_t frame, std::vector<slamfuse::stream::Point>& points) {
                                std::mt19937_64 rng(frame);
                                std::vector<slamfuse::stream::Point> kept;
                                for (const slamfuse::stream::Point& p : points)
                                    if (rng() % 10 == 0) kept.push_back(p);
                                points = std::move(kept);
                                return true;
                            });
    const nlohmann::json aligned = evaluate(run_algorithm(thinned, "loam"), "se3");
    REQUIRE(aligned.contains("ape"));
    MESSAGE("loam ATE se3 with 90% of the points dropped: " << ate(aligned) << " m");
    CHECK(aligned["pairs"].get<int>() == 40);
    CHECK(ate(aligned) <= 1.0);
}

TEST_CASE("loam tracks a synthetic loop and a 10 m/s corridor against the generator's exact trajectory") {
    const auto generate = [](const std::string& name, const std::string& args) {
        const std::string p = slamfuse::test::temp_dir() + "/loam_" + name + ".slam";
        const slamfuse::test::Run r =
            sh(bin("slam-convert") + " synthetic --sensors lidar --beams 16 " + args + " > '" + p + "'");
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        return p;
    };
    // The 30 m-radius loop at 5 m/s, 60 scans (30 m): the bound of kiss's test, under 0.3% of the path.
    const nlohmann::json loop = evaluate(run_algorithm(generate("loop", "--frames 60"), "loam"), "se3");
    MESSAGE("loam ATE se3 on the synthetic loop, 16 beams: " << ate(loop) << " m");
    CHECK(loop["pairs"].get<int>() == 60);
    CHECK(ate(loop) <= 0.08);

    // The corridor at 10 m/s, 150 scans (150 m): 1 m of motion and up to 2.5 degrees of turn within a sweep,
    // the yaw rate swaying every 3 s. Deskewed with the previous step's velocity only, the heading drifted
    // ~0.4-0.5 deg/100 m (docs/algorithms-lidar.md); issue 6's aim, < 1% KITTI segment error, needs it
    // below ~0.3 deg/100 m (a heading drifting w rad/m leaves w L / 2 of a segment of L m as lateral error).
    const std::string out =
        run_algorithm(generate("corridor", "--trajectory corridor --speed 10 --frames 150"), "loam");
    const slamfuse::test::Run r = sh(bin("slam-eval") + " --json --kitti --align se3 < '" + out + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const nlohmann::json corridor = nlohmann::json::parse(r.out);
    const double t_err = corridor["kitti"]["t_err_pct"].get<double>();
    const double r_err = corridor["kitti"]["r_err_deg_per_100m"].get<double>();
    MESSAGE("loam on the 10 m/s corridor: " << corridor["pairs"] << " poses, 100 m segments " << t_err
                                            << " %, " << r_err << " deg/100 m");
    CHECK(corridor["pairs"].get<int>() >= 145);
    CHECK(t_err < 1.0);
    CHECK(r_err < 0.3);
}
