#pragma once
// A portable, seeded random source: the same seed gives the same numbers with every compiler and library
// (std::mt19937_64's output is specified by the standard; the distributions here are our own).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace slamfuse::datasets::synthetic {

class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    /// Uniform in [0, 1): the top 53 bits of one draw.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Standard normal by Box-Muller: sqrt(-2 ln u1) cos(2 pi u2).
    double normal() {
        const double u1 = 1.0 - uniform(); // (0, 1]
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

  private:
    std::mt19937_64 engine_;
};

/// Independent streams from one seed (scene, LiDAR noise, IMU noise), so that adding a sensor leaves the
/// others' data unchanged: splitmix64 of seed and stream number.
inline std::uint64_t substream_seed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

} // namespace slamfuse::datasets::synthetic
