// kiss: KISS-ICP LiDAR odometry (odometry.hpp), one LiDAR in, T_world_body per scan out.
#include "algorithms/lidar/kiss/odometry.hpp"
#include "errors/errors.hpp"
#include "algorithm/registry.hpp"

namespace slamfuse::algorithms::kiss {
namespace {

/// The odometry's config and the front end's vertical correction (empty: by the sensor).
struct KissParams {
    KissConfig odometry;
    std::optional<double> vertical_correction;
};

using algorithm::field;

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<KissParams>(
    "kiss", "KISS-ICP LiDAR odometry: point-to-point ICP on a voxel map with an adaptive threshold",
    {{stream::SensorKind::Lidar, true, "one LiDAR (per-point times enable deskewing)"}},
    algorithm::ParamTable<KissParams>()
        .number("max_range", field(&KissParams::odometry, &KissConfig::max_range), algorithm::above(1),
                "metres; the one real parameter (map voxel = max_range / 100)")
        .number("min_range", field(&KissParams::odometry, &KissConfig::min_range), algorithm::at_least(0),
                "metres; closer points are dropped (also the sensor's own min_range)")
        .flag("deskew", field(&KissParams::odometry, &KissConfig::deskew),
              "motion-compensate scans that carry per-point times")
        .integer("deskew_passes", field(&KissParams::odometry, &KissConfig::deskew_passes),
                 algorithm::at_least(0), "deskew and register again with the registered step's velocity")
        .number_or_auto("vertical_correction", &KissParams::vertical_correction, algorithm::between(-5, 5),
                        "degrees added to each point's elevation; auto = 0.205 for KITTI's HDL-64E, else 0")
        .check([](const KissParams& p) {
            if (p.odometry.min_range >= p.odometry.max_range)
                throw UsageError("kiss: need min_range < max_range");
        }),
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
