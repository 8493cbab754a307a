// loam: LOAM-style LiDAR odometry and mapping (odometry.hpp), one LiDAR in, T_world_body per scan out.
#include "algorithms/lidar/loam/odometry.hpp"
#include "cli/cli.hpp"
#include "run/registry.hpp"

namespace slamfuse::algorithms::loam {
namespace {

// The registration below still names these lidar:: (their namespace before the family layout).
namespace lidar {
using algorithms::lidar::make_lidar_algorithm;
using loam::LoamConfig;
using loam::LoamOdometry;
} // namespace lidar

SLAMFUSE_REGISTER_ALGORITHM(run::AlgorithmInfo{
    .name = "loam",
    .summary = "LOAM LiDAR odometry and mapping: edge and planar features per ring, point-to-line and "
               "point-to-plane Gauss-Newton against a local feature map",
    .sensors = {{stream::SensorKind::Lidar, true,
                 "one LiDAR (rings from the ring field or the elevation; "
                 "per-point times enable deskewing)"}},
    .params = {{"max_range", "100",
                "metres; farther points are dropped, and map points farther from the sensor"},
               {"min_range", "0", "metres; closer points are dropped (also the sensor's own min_range)"},
               {"deskew", "true", "motion-compensate scans that carry per-point times"},
               {"deskew_passes", "1", "deskew and register again with the registered step's velocity"},
               {"edge_voxel", "0.2", "metres; one edge point per voxel, in the scan and in the map"},
               {"plane_voxel", "0.4", "metres; one planar point per voxel, in the scan and in the map"},
               {"edges_per_sector", "20", "most edge points per ring sector (6 sectors a ring)"},
               {"planes_per_sector", "50", "most planar points per ring sector"},
               {"edge_threshold", "0.05", "smoothness c above which a point may be an edge"},
               {"plane_threshold", "0.002", "smoothness c below which a point may be planar"},
               {"iterations", "15", "most Gauss-Newton iterations a scan (correspondences found anew each)"},
               {"rings", "field",
                "field: the stream's ring field when it has one, else from the elevation; "
                "elevation: always from the elevation (beams and fov of the sensor description)"},
               {"vertical_correction", "auto",
                "degrees added to each point's elevation; auto = 0.205 for KITTI's HDL-64E, else 0"}},
    .make =
        [](const run::Params& p) {
            lidar::LoamConfig config;
            config.max_range = p.number("max_range");
            config.min_range = p.number("min_range");
            config.deskew = p.flag("deskew");
            config.deskew_passes = static_cast<int>(p.integer("deskew_passes"));
            config.edge_voxel = p.number("edge_voxel");
            config.plane_voxel = p.number("plane_voxel");
            config.features.edges_per_sector = static_cast<int>(p.integer("edges_per_sector"));
            config.features.planes_per_sector = static_cast<int>(p.integer("planes_per_sector"));
            config.features.edge_threshold = p.number("edge_threshold");
            config.features.plane_threshold = p.number("plane_threshold");
            config.registration.max_iterations = static_cast<int>(p.integer("iterations"));
            if (!(config.max_range > 1) || !(config.min_range >= 0) || config.min_range >= config.max_range)
                throw cli::UsageError("loam: need 0 <= min_range < max_range and max_range > 1");
            if (!(config.edge_voxel > 0) || !(config.plane_voxel > 0))
                throw cli::UsageError("loam: edge_voxel and plane_voxel must be positive");
            if (config.features.edges_per_sector < 1 || config.features.planes_per_sector < 1 ||
                config.registration.max_iterations < 1 || config.deskew_passes < 0)
                throw cli::UsageError("loam: edges_per_sector, planes_per_sector and iterations must be >= "
                                      "1, deskew_passes >= 0");
            if (!(config.features.plane_threshold >= 0) ||
                !(config.features.edge_threshold >= config.features.plane_threshold))
                throw cli::UsageError("loam: need 0 <= plane_threshold <= edge_threshold");
            const std::string rings = p.text("rings");
            if (rings != "field" && rings != "elevation")
                throw cli::UsageError("loam: rings must be field or elevation, got " + rings);
            const std::string correction = p.text("vertical_correction");
            if (correction != "auto") p.number("vertical_correction");
            config.rings.use_field = rings == "field";
            return lidar::make_lidar_algorithm(
                [config](const stream::SensorInfo& lidar) {
                    lidar::LoamConfig c = config;
                    c.min_range = std::max(c.min_range, lidar.min_range);
                    c.rings.beams = lidar.beams;
                    c.rings.fov_up_deg = lidar.fov_up_deg;
                    c.rings.fov_down_deg = lidar.fov_down_deg;
                    return std::make_unique<lidar::LoamOdometry>(c);
                },
                correction);
        },
});

} // namespace
} // namespace slamfuse::algorithms::loam
