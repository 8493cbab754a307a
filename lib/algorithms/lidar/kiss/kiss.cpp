// kiss: KISS-ICP LiDAR odometry (odometry.hpp), one LiDAR in, T_world_body per scan out.
#include "algorithms/lidar/kiss/odometry.hpp"
#include "cli/cli.hpp"
#include "run/registry.hpp"

namespace slamfuse::algorithms::kiss {
namespace {

// The registration below still names these lidar:: (their namespace before the family layout).
namespace lidar {
using algorithms::lidar::make_lidar_algorithm;
using kiss::KissConfig;
using kiss::KissOdometry;
} // namespace lidar

SLAMFUSE_REGISTER_ALGORITHM(run::AlgorithmInfo{
    .name = "kiss",
    .summary = "KISS-ICP LiDAR odometry: point-to-point ICP on a voxel map with an adaptive threshold",
    .sensors = {{stream::SensorKind::Lidar, true, "one LiDAR (per-point times enable deskewing)"}},
    .params = {{"max_range", "100", "metres; the one real parameter (map voxel = max_range / 100)"},
               {"min_range", "0", "metres; closer points are dropped (also the sensor's own min_range)"},
               {"deskew", "true", "motion-compensate scans that carry per-point times"},
               {"deskew_passes", "1", "deskew and register again with the registered step's velocity"},
               {"vertical_correction", "auto",
                "degrees added to each point's elevation; auto = 0.205 for KITTI's HDL-64E, else 0"}},
    .make =
        [](const run::Params& p) {
            lidar::KissConfig config;
            config.max_range = p.number("max_range");
            config.min_range = p.number("min_range");
            config.deskew = p.flag("deskew");
            config.deskew_passes = static_cast<int>(p.integer("deskew_passes"));
            if (config.deskew_passes < 0) throw cli::UsageError("kiss: deskew_passes must be >= 0");
            if (!(config.max_range > 1) || !(config.min_range >= 0) || config.min_range >= config.max_range)
                throw cli::UsageError("kiss: need 0 <= min_range < max_range and max_range > 1");
            const std::string correction = p.text("vertical_correction");
            if (correction != "auto") p.number("vertical_correction");
            return lidar::make_lidar_algorithm(
                [config](const stream::SensorInfo& lidar) {
                    lidar::KissConfig c = config;
                    c.min_range = std::max(c.min_range, lidar.min_range);
                    return std::make_unique<lidar::KissOdometry>(c);
                },
                correction);
        },
});

} // namespace
} // namespace slamfuse::algorithms::kiss
