#pragma once
// Constant-velocity motion model shared by the LiDAR methods: the last pose, its stamp, and the twist per
// second of the last step, xi = log(T_prev^-1 T) / dt (the sensor's motion in its own frame);
// the prediction at stamp s is T exp((s - stamp) xi).
#include "geometry/lie.hpp"

namespace slamfuse::algorithms::lidar {

using geometry::se3_exp;
using geometry::se3_log;
using geometry::Vector6d;

struct MotionModel {
    bool started = false;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); // last T_world_sensor
    double stamp = 0;
    Vector6d velocity = Vector6d::Zero();

    Eigen::Isometry3d predict(double at) const { return pose * se3_exp((at - stamp) * velocity); }
    /// Takes a new pose; the velocity follows from the step since the last one.
    void accept(const Eigen::Isometry3d& next, double at) {
        const double dt = at - stamp;
        velocity = started && dt > 0 ? Vector6d(se3_log(pose.inverse() * next) / dt) : Vector6d::Zero();
        pose = next;
        stamp = at;
        started = true;
    }
    /// Starts again at `at_pose` at rest.
    void reset(const Eigen::Isometry3d& at_pose, double at) {
        pose = at_pose;
        stamp = at;
        velocity.setZero();
        started = true;
    }
};

} // namespace slamfuse::algorithms::lidar
