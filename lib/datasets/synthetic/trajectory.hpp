#pragma once
// Smooth, known trajectories of a ground vehicle (body: x forward, y left, z up) and their derivatives.
#include <Eigen/Geometry>
#include <string>

namespace slamfuse::datasets::synthetic {

enum class Shape { Loop, FigureEight, Corridor };
Shape shape_from_string(
    const std::string& name); // "loop", "figure-eight", "corridor"; throws invalid_argument
std::string to_string(Shape shape);

struct TrajectoryConfig {
    Shape shape = Shape::Loop;
    double speed = 5.0;  // m/s (loop, corridor: exactly; figure eight: on average)
    double size = 30.0;  // loop radius / figure-eight half width / corridor sway period, m
    double height = 0.5; // body height above the ground, m
    double sway = 1.0;   // corridor: lateral amplitude, m
};

/// Position, velocity, acceleration (world), heading and its rate at time t.
struct State {
    Eigen::Vector3d p, v, a;
    double yaw = 0, yaw_rate = 0;
};

/// Analytic derivatives, with phase phi = w t:
///   loop          p = R (cos phi, sin phi),                 w = speed / R
///   figure eight  p = A (sin phi, sin phi cos phi) (Gerono), w = 2 pi speed / perimeter
///   corridor      p = (s, sway sin(k s)), s = speed t,       k = 2 pi / size
/// yaw = atan2(vy, vx), yaw rate = (vx ay - vy ax) / (vx^2 + vy^2); orientation R = Rz(yaw).
State state_at(const TrajectoryConfig& config, double t);
Eigen::Isometry3d pose_at(const TrajectoryConfig& config, double t);

} // namespace slamfuse::datasets::synthetic
