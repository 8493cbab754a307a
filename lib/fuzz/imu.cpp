#include "fuzz/imu.hpp"

#include "fuzz/rng.hpp"

#include <algorithm>
#include <stdexcept>

namespace slamfuse::fuzz {

void perturb_imu(const std::string& kind, const Values& v, std::vector<stream::ImuSample>& samples,
                 std::uint64_t seed) {
    Rng rng(seed);
    if (kind == "imu_bias") {
        const double g[3] = {get(v, "gyro_x"), get(v, "gyro_y"), get(v, "gyro_z")};
        const double a[3] = {get(v, "accel_x"), get(v, "accel_y"), get(v, "accel_z")};
        for (auto& s : samples)
            for (int k = 0; k < 3; ++k) {
                s.gyro[k] += g[k];
                s.accel[k] += a[k];
            }
    } else if (kind == "imu_noise") {
        const double gs = get(v, "gyro_stddev"), as = get(v, "accel_stddev");
        for (auto& s : samples) {
            for (auto& g : s.gyro)
                g += rng.normal(0, gs);
            for (auto& a : s.accel)
                a += rng.normal(0, as);
        }
    } else if (kind == "imu_scale") {
        const double gk = get(v, "gyro"), ak = get(v, "accel");
        for (auto& s : samples) {
            for (auto& g : s.gyro)
                g *= gk;
            for (auto& a : s.accel)
                a *= ak;
        }
    } else if (kind == "imu_spikes") {
        const double p = get(v, "probability"), gm = get(v, "gyro"), am = get(v, "accel");
        for (auto& s : samples) {
            if (!rng.chance(p)) continue;
            s.gyro[rng.below(3)] += rng.chance(0.5) ? gm : -gm;
            s.accel[rng.below(3)] += rng.chance(0.5) ? am : -am;
        }
    } else if (kind == "imu_dropout") {
        const double p = get(v, "probability");
        samples.erase(
            std::remove_if(samples.begin(), samples.end(), [&](const auto&) { return rng.chance(p); }),
            samples.end());
    } else {
        throw std::invalid_argument("not an IMU perturbation: " + kind);
    }
}

} // namespace slamfuse::fuzz
