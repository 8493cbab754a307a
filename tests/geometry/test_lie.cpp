// SE(3)/SO(3) maths of geometry/lie.hpp and geometry/se3.hpp as property tests, in the style of a Lie-group
// library's generic tests: one set of checks run over a fixed list of sampled elements (identity, tiny angles
// 1e-13..1e-6 around the series thresholds, angles near and at pi, pure, large and huge translations, generic
// twists). Expected values come from independent definitions written out here: Rodrigues' formula, the
// power series of V = sum_k [w]x^k / (k+1)!, the adjoint from its block definition, central differences.
// Tolerances: rotations come out within a few ulps, so rotation entries and twists' w are compared to 1e-12
// (w relative to |w|: an angle of 1e-10 must not come out 0), near pi too (measured: 1e-15). Translations
// relative to their size: 1e-12, except where the closed forms for angles t >= 1e-6 cancel (measured at
// t = 1e-6: exp 3.5e-11, log 7e-5; at 1e-4: 2e-13, 4e-9; at 1e-2: 1e-15, 2e-13). cos t is rounded by up to
// eps / 2 against 1 - cos t = t^2 / 2, a relative error eps / t^2 in 1 - cos t, which
//  - exp's (1 - cos t) / t^2 carries, times |[w]x v| <= t |v|: eps / t relative in V v;
//  - log's (1 - t sin t / (2 (1 - cos t))) / t^2 = 1/12 + ... carries divided by t^2, times
//    |[w]x^2 p| <= t^2 |p|: eps / t^2 relative.
// Both are kept (the LiDAR methods' poses must stay bit-identical) and bounded here by twice that.
#include "geometry/lie.hpp"
#include "geometry/se3.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using slamfuse::geometry::rotation_angle;
using slamfuse::geometry::se3_exp;
using slamfuse::geometry::se3_log;
using slamfuse::geometry::Vector6d;
namespace geometry = slamfuse::geometry;

namespace {

constexpr double pi = std::numbers::pi;

struct TwistSample {
    std::string name;
    Vector6d xi; // (v, w)
};

std::string number(double x) {
    std::ostringstream out;
    out << x;
    return out.str();
}

Vector6d twist(const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
    Vector6d xi;
    xi << v, w;
    return xi;
}

/// Twists with |w| < pi, where log is the inverse of exp.
std::vector<TwistSample> twist_samples() {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Vector3d v(0.3, -1.2, 2.5);
    std::vector<TwistSample> out = {
        {"identity", Vector6d::Zero()},
        {"pure translation", twist(v, Eigen::Vector3d::Zero())},
        {"large translation", twist({1e3, -2e3, 5e2}, {0.01, 0.02, -0.03})},
        {"huge pure translation", twist({4e5, 1e5, -3e5}, Eigen::Vector3d::Zero())},
        {"tiny translation", twist({1e-9, -2e-9, 3e-10}, {0.2, 0.1, -0.3})},
        {"pure rotation", twist(Eigen::Vector3d::Zero(), {0.4, -0.7, 1.1})},
        {"generic 1", twist({0.1, 0.2, 0.3}, {-0.5, 0.25, 0.75})},
        {"generic 2", twist({-4, 7, 1.5}, {2.0, -0.5, 1.0})},
        {"generic 3", twist({12, -3, 0.5}, {0.05, 0.0, -0.02})},
        {"along the axis", twist(2 * axis, 1.5 * axis)},
    };
    for (const double angle :
         {1e-13, 1e-12, 2e-12, 1e-10, 1e-8, 0.999e-6, 1e-6, 1.001e-6, 1e-5, 1e-4, 1e-3, 1e-2})
        out.push_back({"angle " + number(angle), twist(v, angle * axis)});
    for (const double gap : {1e-3, 1e-6, 1e-9})
        out.push_back({"angle pi - " + number(gap), twist(v, (pi - gap) * axis)});
    return out;
}

/// [w]x from its definition: column i is w x e_i.
Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i)
        m.col(i) = w.cross(Eigen::Vector3d::Unit(i));
    return m;
}

/// Rodrigues: R = I + sin t / t K + (1 - cos t) / t^2 K^2, K = [w]x, t = |w|, with 1 - cos t = 2 sin^2(t/2)
/// (no cancellation for small t).
Eigen::Matrix3d rodrigues(const Eigen::Vector3d& w) {
    const double t = w.norm();
    if (t == 0) return Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d K = hat(w);
    const double half_sin = std::sin(t / 2);
    return Eigen::Matrix3d::Identity() + std::sin(t) / t * K + 2 * half_sin * half_sin / (t * t) * K * K;
}

/// V = sum_k K^k / (k+1)!, the integral of exp(s K) over s in [0, 1]; 40 terms leave |w|^40 / 41! < 1e-28
/// for |w| <= pi.
Eigen::Matrix3d v_series(const Eigen::Vector3d& w) {
    const Eigen::Matrix3d K = hat(w);
    Eigen::Matrix3d term = Eigen::Matrix3d::Identity(), sum = Eigen::Matrix3d::Identity();
    for (int k = 1; k < 40; ++k) {
        term = term * K / (k + 1);
        sum += term;
    }
    return sum;
}

/// exp of the twist (v, w) from the independent definitions: (Rodrigues(w), V v).
Eigen::Isometry3d exp_reference(const Vector6d& xi) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = rodrigues(xi.tail<3>());
    T.translation() = v_series(xi.tail<3>()) * xi.head<3>();
    return T;
}

/// Ad_T for twists (v, w): [[R, [t]x R], [0, R]], so that T exp(xi) T^-1 = exp(Ad_T xi).
Eigen::Matrix<double, 6, 6> adjoint(const Eigen::Isometry3d& T) {
    const Eigen::Matrix3d R = T.linear();
    Eigen::Matrix<double, 6, 6> ad = Eigen::Matrix<double, 6, 6>::Zero();
    ad.topLeftCorner<3, 3>() = R;
    ad.topRightCorner<3, 3>() = hat(T.translation()) * R;
    ad.bottomRightCorner<3, 3>() = R;
    return ad;
}

/// |a - b| / |b|, or |a| when b = 0 (a zero must come out as zero, or as rounding far below the tolerance).
double relative(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const double scale = b.norm();
    return scale == 0 ? a.norm() : (a - b).norm() / scale;
}

constexpr double eps = std::numeric_limits<double>::epsilon();

/// Relative accuracy of exp's translation at the angle |w| (see the file's comment): 1e-12, and 2 eps / t
/// more where the closed form (t >= 1e-6) cancels.
double exp_tolerance(const Vector6d& xi) {
    const double t = xi.tail<3>().norm();
    return 1e-12 + (t < 1e-6 ? 0 : 2 * eps / t);
}
/// The same for log's translation: 2 eps / t^2 more for t >= 1e-6.
double log_tolerance(const Vector6d& xi) {
    const double t = xi.tail<3>().norm();
    return 1e-12 + (t < 1e-6 ? 0 : 2 * eps / (t * t));
}

/// Compares twists part by part (a rotation of 1e-10 next to a translation of 1e3 must not hide): w to
/// 1e-12 relative, v to `v_tolerance` relative.
void check_twist(const Vector6d& got, const Vector6d& want, double v_tolerance) {
    CHECK(relative(got.tail<3>(), want.tail<3>()) <= 1e-12);
    CHECK(relative(got.head<3>(), want.head<3>()) <= v_tolerance);
}

/// vee(R - R^T) = 2 sin t axis.
Eigen::Vector3d vee_of_skew_part(const Eigen::Matrix3d& R) {
    return {R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)};
}

/// A rotation's skew part relatively (else a rotation by 1e-13 could come out as the identity, within 1e-12
/// of it): the off-diagonal entries (1 - cos t) a_i a_j +- sin t a_k of a rotation computed directly (not
/// composed) are rounded relative to their size, so the skew part carries an absolute rounding of a few
/// eps (1 - cos t), which matters near pi only.
void check_small_rotation(const Eigen::Matrix3d& got, const Eigen::Matrix3d& want) {
    const Eigen::Vector3d want_vee = vee_of_skew_part(want);
    const double one_minus_cos = (3 - want.trace()) / 2;
    CHECK((vee_of_skew_part(got) - want_vee).norm() <= 1e-12 * want_vee.norm() + 8 * eps * one_minus_cos);
}

/// Rotation entries to 1e-12 absolutely (they are at most 1), translation to `tolerance` relative to
/// `scale`, by default the size of the expected one (or 1).
void check_pose(const Eigen::Isometry3d& got, const Eigen::Isometry3d& want, double tolerance,
                double scale = 0) {
    CHECK((got.linear() - want.linear()).cwiseAbs().maxCoeff() <= 1e-12);
    scale = std::max({1.0, scale, want.translation().norm()});
    CHECK((got.translation() - want.translation()).norm() <= tolerance * scale);
}

/// Elements of SE(3): the exp of every twist sample, and the rotations by exactly pi, where the twist's sign
/// is ambiguous (log may return either -w or w).
std::vector<std::pair<std::string, Eigen::Isometry3d>> pose_samples() {
    std::vector<std::pair<std::string, Eigen::Isometry3d>> out;
    for (const TwistSample& s : twist_samples())
        out.emplace_back(s.name, exp_reference(s.xi));
    for (const Eigen::Vector3d& axis :
         {Eigen::Vector3d(Eigen::Vector3d::UnitX()), Eigen::Vector3d(1, 1, 1).normalized(),
          Eigen::Vector3d(-0.3, 0.9, 0.2).normalized()})
        out.emplace_back("angle pi", exp_reference(twist({1, -2, 3}, pi * axis)));
    return out;
}

/// Central differences of f at 0 along each twist coordinate, step h: truncation O(h^2 |f'''|), rounding
/// O(eps |f| / h); with h = 1e-6 both are about 1e-10 |f|.
template <class F> Eigen::Matrix<double, 3, 6> central_differences(F f) {
    const double h = 1e-6;
    Eigen::Matrix<double, 3, 6> J;
    for (int k = 0; k < 6; ++k) {
        const Vector6d d = h * Vector6d::Unit(k);
        J.col(k) = (f(d) - f(-d)) / (2 * h);
    }
    return J;
}

/// [I, -[p]x]: d/dxi exp(xi) p at xi = 0, as kiss's and loam's registrations use it.
Eigen::Matrix<double, 3, 6> point_jacobian(const Eigen::Vector3d& p) {
    Eigen::Matrix<double, 3, 6> J;
    J << Eigen::Matrix3d::Identity(), -hat(p);
    return J;
}

} // namespace

TEST_CASE("lie: skew is the cross-product matrix") {
    const Eigen::Vector3d a(0.3, -1.5, 2.0), b(-4.0, 0.25, 1.0);
    CHECK((geometry::skew(a) * b - a.cross(b)).norm() == 0);
    CHECK((geometry::skew(a) + geometry::skew(a).transpose()).norm() == 0);
}

TEST_CASE("lie: exp equals Rodrigues' rotation and the series of V") {
    for (const TwistSample& s : twist_samples()) {
        CAPTURE(s.name);
        check_pose(se3_exp(s.xi), exp_reference(s.xi), exp_tolerance(s.xi));
        check_small_rotation(se3_exp(s.xi).linear(), exp_reference(s.xi).linear());
        // The rotation is orthonormal with determinant 1.
        const Eigen::Matrix3d R = se3_exp(s.xi).linear();
        CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= 1e-14);
        CHECK(std::abs(R.determinant() - 1) <= 1e-14);
    }
}

TEST_CASE("lie: log(exp(xi)) == xi for |w| < pi, with exp the independent one and the library's") {
    for (const TwistSample& s : twist_samples()) {
        CAPTURE(s.name);
        check_twist(se3_log(exp_reference(s.xi)), s.xi, log_tolerance(s.xi));
        check_twist(se3_log(se3_exp(s.xi)), s.xi, log_tolerance(s.xi) + exp_tolerance(s.xi));
    }
}

TEST_CASE("lie: exp(log(T)) == T, the rotations by pi included") {
    for (const auto& [name, T] : pose_samples()) {
        CAPTURE(name);
        const Vector6d xi = se3_log(T);
        check_pose(se3_exp(xi), T, log_tolerance(xi) + exp_tolerance(xi));
        check_small_rotation(se3_exp(xi).linear(), T.linear());
        CHECK(xi.tail<3>().norm() <= pi);
    }
}

TEST_CASE("lie: exp(a) exp(-a) == I and one-parameter subgroups exp(s a) exp(t a) == exp((s + t) a)") {
    for (const TwistSample& s : twist_samples()) {
        CAPTURE(s.name);
        // The translations cancel: rounding is relative to theirs.
        const double scale = se3_exp(s.xi).translation().norm();
        check_pose(se3_exp(s.xi) * se3_exp(-s.xi), Eigen::Isometry3d::Identity(), 2 * exp_tolerance(s.xi),
                   scale);
        check_pose(se3_exp(0.25 * s.xi) * se3_exp(0.5 * s.xi), exp_reference(0.75 * s.xi),
                   exp_tolerance(0.25 * s.xi) + exp_tolerance(0.5 * s.xi));
    }
}

TEST_CASE("lie: log(T^-1) == -log(T) and log(T1 T2) of commuting elements adds") {
    for (const TwistSample& s : twist_samples()) {
        CAPTURE(s.name);
        const Eigen::Isometry3d T = exp_reference(s.xi);
        check_twist(se3_log(T.inverse()), -s.xi, log_tolerance(s.xi));
        // exp(a/3) and exp(a/2) commute: the log of their product is 5/6 a.
        const Vector6d sum = 5.0 / 6 * s.xi;
        check_twist(se3_log(exp_reference(s.xi / 3) * exp_reference(s.xi / 2)), sum, log_tolerance(sum));
    }
}

TEST_CASE("lie: adjoint, T exp(xi) T^-1 == exp(Ad_T xi)") {
    const std::vector<TwistSample> twists = twist_samples();
    for (const auto& [name, T] : pose_samples()) {
        CAPTURE(name);
        for (const TwistSample& s : twists) {
            CAPTURE(s.name);
            const Vector6d moved = adjoint(T) * s.xi;
            // Conjugation moves the translation by up to |t| |w|; measure it against the larger pose.
            const double scale = std::max({1.0, T.translation().norm(), moved.head<3>().norm()});
            const Eigen::Isometry3d want = se3_exp(moved), got = T * se3_exp(s.xi) * T.inverse();
            CHECK((got.linear() - want.linear()).cwiseAbs().maxCoeff() <= 1e-12);
            CHECK((got.translation() - want.translation()).norm() <= 2 * exp_tolerance(s.xi) * scale);
        }
    }
}

TEST_CASE(
    "lie: Jacobians of exp(xi) p at 0, left [I, -[p]x] and right R [I, -[p]x], by central differences") {
    const std::vector<Eigen::Vector3d> points = {
        Eigen::Vector3d::Zero(), {1, 0, 0}, {0.3, -2.0, 5.0}, {40, -12, 3}, {1e-7, 2e-7, -3e-7}};
    for (const auto& [name, T] : pose_samples()) {
        CAPTURE(name);
        for (const Eigen::Vector3d& p : points) {
            CAPTURE(p.transpose());
            const Eigen::Vector3d q = T * p;
            // Left: d/dxi exp(xi) T p = [I, -[T p]x] (kiss's ICP and loam's registration: T <- exp(dx) T).
            const auto left = [&](const Vector6d& d) -> Eigen::Vector3d { return se3_exp(d) * q; };
            CHECK((central_differences(left) - point_jacobian(q)).norm() <= 1e-8 * std::max(1.0, q.norm()));
            // Right: d/dxi T exp(xi) p = R [I, -[p]x] (the motion model: T exp(dt xi)); T's translation
            // cancels in the differences and is left out, so that it does not round them.
            const auto right = [&](const Vector6d& d) -> Eigen::Vector3d {
                return T.linear() * (se3_exp(d) * p);
            };
            const Eigen::Matrix<double, 3, 6> want = T.linear() * point_jacobian(p);
            CHECK((central_differences(right) - want).norm() <= 1e-8 * std::max(1.0, p.norm()));
        }
    }
}

TEST_CASE("lie: rotation_angle against the sampled angle and acos((tr R - 1) / 2)") {
    const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 0.9, -0.4).normalized();
    for (const double angle : {0.0, 1e-12, 1e-10, 1e-6, 1e-3, 0.5, 1.0, 2.0, 3.0, pi - 1e-6, pi - 1e-9, pi}) {
        CAPTURE(angle);
        const Eigen::Matrix3d R = rodrigues(angle * axis);
        const double got = rotation_angle(R);
        // Relative below 1 rad (an angle of 1e-10 must not come out 0), absolute above; 0 exactly.
        CHECK(std::abs(got - angle) <= 1e-12 * std::min(1.0, angle));
        // acos loses half the digits near 0 and pi (its slope 1/sin is unbounded): compared away from them.
        if (angle > 1e-3 && angle < pi - 1e-3) CHECK(std::abs(got - std::acos((R.trace() - 1) / 2)) <= 1e-12);
    }
}

TEST_CASE("lie: Sim3 apply is the product of the 4x4 similarity and pose matrices") {
    geometry::Sim3 S;
    S.scale = 2.5;
    S.rotation = rodrigues({0.3, -0.2, 1.1});
    S.translation = {10, -4, 0.5};
    for (const auto& [name, P] : pose_samples()) {
        CAPTURE(name);
        Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
        M.topLeftCorner<3, 3>() = S.scale * S.rotation;
        M.topRightCorner<3, 1>() = S.translation;
        const Eigen::Matrix4d product = M * P.matrix();
        const geometry::Pose3 got = geometry::apply(S, P);
        CHECK((got.linear() - product.topLeftCorner<3, 3>() / S.scale).cwiseAbs().maxCoeff() <= 1e-14);
        const Eigen::Vector3d want = product.topRightCorner<3, 1>();
        CHECK((got.translation() - want).norm() <= 1e-14 * std::max(1.0, want.norm()));
    }
}
