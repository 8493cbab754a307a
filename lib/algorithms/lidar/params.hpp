#pragma once
// The parameters every LiDAR algorithm shares: its odometry's max_range and min_range (a config struct
// with those two fields) and the front end's vertical correction, in one table its own rows extend.
#include "algorithm/params.hpp"

#include <optional>
#include <string>

namespace slamfuse::algorithms::lidar {

template <class Config> struct LidarParams {
    Config odometry;
    std::optional<double> vertical_correction; // degrees; empty: by the sensor (vertical_correction_for)
};

/// The shared rows of `algorithm`'s table; `max_range_help` says what max_range does for it.
template <class Config>
algorithm::ParamTable<LidarParams<Config>> lidar_table(const std::string& algorithm_name,
                                                       const std::string& max_range_help) {
    using Params = LidarParams<Config>;
    return algorithm::ParamTable<Params>()
        .number("max_range", algorithm::field(&Params::odometry, &Config::max_range), algorithm::above(1),
                max_range_help)
        .number("min_range", algorithm::field(&Params::odometry, &Config::min_range), algorithm::at_least(0),
                "metres; closer points are dropped (also the sensor's own min_range)")
        .number_or_auto("vertical_correction", &Params::vertical_correction, algorithm::between(-5, 5),
                        "degrees added to each point's elevation; auto = 0.205 for KITTI's HDL-64E, else 0")
        .check([algorithm_name](const Params& p) {
            if (p.odometry.min_range >= p.odometry.max_range)
                throw UsageError(algorithm_name + ": need min_range < max_range");
        });
}

} // namespace slamfuse::algorithms::lidar
