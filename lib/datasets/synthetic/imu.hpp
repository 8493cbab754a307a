#pragma once
// An IMU on the body from the trajectory's analytic derivatives, with white noise and random-walk bias.
#include "datasets/synthetic/random.hpp"
#include "datasets/synthetic/trajectory.hpp"
#include "stream/records.hpp"

namespace slamfuse::datasets::synthetic {

struct ImuConfig {
    double rate_hz = 200;
    // Continuous-time densities (EuRoC's ADIS16448 values).
    double gyro_noise = 1.6968e-4, gyro_random_walk = 1.9393e-5; // rad/s/sqrt(Hz), rad/s^2/sqrt(Hz)
    double accel_noise = 2.0e-3, accel_random_walk = 3.0e-3;     // m/s^2/sqrt(Hz), m/s^3/sqrt(Hz)
    double gravity = 9.81;
};

/// The IMU's state: biases, and its own random stream.
class ImuModel {
  public:
    ImuModel(const ImuConfig& config, std::uint64_t seed) : config_(config), rng_(seed) {}
    /// Noise-free reading at t: w = (0, 0, yaw rate), f = R^T (a - g) with g = (0, 0, -gravity).
    static stream::ImuSample ideal(const TrajectoryConfig& trajectory, const ImuConfig& config, double t);
    /// The next sample (call in time order, every 1 / rate_hz): ideal + bias + white noise sigma / sqrt(dt);
    /// then the biases walk by sigma_rw sqrt(dt) N(0, 1).
    stream::ImuSample sample(const TrajectoryConfig& trajectory, double t, std::int64_t stamp_ns);

  private:
    ImuConfig config_;
    Random rng_;
    std::array<double, 3> gyro_bias_{}, accel_bias_{};
};

} // namespace slamfuse::datasets::synthetic
