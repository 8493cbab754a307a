// kiss: KISS-ICP LiDAR odometry (odometry.hpp), one LiDAR in, T_world_body per scan out.
#include "algorithm/registry.hpp"
#include "algorithms/lidar/kiss/odometry.hpp"
#include "algorithms/lidar/params.hpp"

namespace slamfuse::algorithms::kiss {
namespace {

using KissParams = lidar::LidarParams<KissConfig>;
using algorithm::field;

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<KissParams>(
    "kiss", "KISS-ICP LiDAR odometry: point-to-point ICP on a voxel map with an adaptive threshold",
    {{stream::SensorKind::Lidar, true, "one LiDAR (per-point times enable deskewing)"}},
    lidar::lidar_table<KissConfig>("kiss", "metres; the one real parameter (map voxel = max_range / 100)")
        .flag("deskew", field(&KissParams::odometry, &KissConfig::deskew),
              "motion-compensate scans that carry per-point times")
        .integer("deskew_passes", field(&KissParams::odometry, &KissConfig::deskew_passes),
                 algorithm::at_least(0), "deskew and register again with the registered step's velocity"),
    [](const KissParams& p) {
        return lidar::make_lidar_algorithm(
            [config = p.odometry](const stream::SensorInfo& lidar) {
                KissConfig c = config;
                c.min_range = std::max(c.min_range, lidar.min_range);
                return std::make_unique<KissOdometry>(c);
            },
            p.vertical_correction);
    }));

} // namespace
} // namespace slamfuse::algorithms::kiss
