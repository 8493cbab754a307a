#include "datasets/synthetic/trajectory.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slamfuse::datasets::synthetic {

Shape shape_from_string(const std::string& name) {
    if (name == "loop") return Shape::Loop;
    if (name == "figure-eight" || name == "figure8") return Shape::FigureEight;
    if (name == "corridor") return Shape::Corridor;
    throw std::invalid_argument("unknown trajectory '" + name + "' (loop, figure-eight, corridor)");
}

std::string to_string(Shape shape) {
    switch (shape) {
    case Shape::Loop:
        return "loop";
    case Shape::FigureEight:
        return "figure-eight";
    case Shape::Corridor:
        return "corridor";
    }
    return "?";
}

namespace {
/// Perimeter of the Gerono lemniscate of half width A, by the trapezoid rule on |dp/dphi|.
double gerono_perimeter(double A) {
    constexpr int n = 4096;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
        const double phi = 2 * std::numbers::pi * (i + 0.5) / n;
        sum += A * std::hypot(std::cos(phi), std::cos(2 * phi));
    }
    return sum * 2 * std::numbers::pi / n;
}
} // namespace

State state_at(const TrajectoryConfig& c, double t) {
    State s;
    double x = 0, y = 0, vx = 0, vy = 0, ax = 0, ay = 0;
    switch (c.shape) {
    case Shape::Loop: {
        const double w = c.speed / c.size, phi = w * t;
        x = c.size * std::cos(phi), y = c.size * std::sin(phi);
        vx = -c.size * w * std::sin(phi), vy = c.size * w * std::cos(phi);
        ax = -c.size * w * w * std::cos(phi), ay = -c.size * w * w * std::sin(phi);
        break;
    }
    case Shape::FigureEight: {
        static thread_local double cached_size = -1, cached_perimeter = 0;
        if (cached_size != c.size) cached_size = c.size, cached_perimeter = gerono_perimeter(c.size);
        const double w = 2 * std::numbers::pi * c.speed / cached_perimeter, phi = w * t, A = c.size;
        x = A * std::sin(phi), y = A * 0.5 * std::sin(2 * phi);
        vx = A * w * std::cos(phi), vy = A * w * std::cos(2 * phi);
        ax = -A * w * w * std::sin(phi), ay = -2 * A * w * w * std::sin(2 * phi);
        break;
    }
    case Shape::Corridor: {
        const double k = 2 * std::numbers::pi / c.size, sx = c.speed * t;
        x = sx, y = c.sway * std::sin(k * sx);
        vx = c.speed, vy = c.sway * k * c.speed * std::cos(k * sx);
        ax = 0, ay = -c.sway * k * k * c.speed * c.speed * std::sin(k * sx);
        break;
    }
    }
    s.p = {x, y, c.height};
    s.v = {vx, vy, 0};
    s.a = {ax, ay, 0};
    s.yaw = std::atan2(vy, vx);
    s.yaw_rate = (vx * ay - vy * ax) / (vx * vx + vy * vy);
    return s;
}

Eigen::Isometry3d pose_at(const TrajectoryConfig& c, double t) {
    const State s = state_at(c, t);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = s.p;
    return T;
}

} // namespace slamfuse::datasets::synthetic
