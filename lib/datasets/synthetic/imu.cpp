#include "datasets/synthetic/imu.hpp"

#include <cmath>

namespace slamfuse::datasets::synthetic {

stream::ImuSample ImuModel::ideal(const TrajectoryConfig& trajectory, const ImuConfig& config, double t) {
    const State s = state_at(trajectory, t);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector3d f = R.transpose() * (s.a + Eigen::Vector3d(0, 0, config.gravity));
    return {0, {0, 0, s.yaw_rate}, {f.x(), f.y(), f.z()}};
}

stream::ImuSample ImuModel::sample(const TrajectoryConfig& trajectory, double t, std::int64_t stamp_ns) {
    stream::ImuSample m = ideal(trajectory, config_, t);
    m.stamp_ns = stamp_ns;
    const double dt = 1.0 / config_.rate_hz, sq = std::sqrt(dt);
    for (int k = 0; k < 3; ++k) {
        m.gyro[k] += gyro_bias_[k] + config_.gyro_noise / sq * rng_.normal();
        m.accel[k] += accel_bias_[k] + config_.accel_noise / sq * rng_.normal();
        gyro_bias_[k] += config_.gyro_random_walk * sq * rng_.normal();
        accel_bias_[k] += config_.accel_random_walk * sq * rng_.normal();
    }
    return m;
}

} // namespace slamfuse::datasets::synthetic
