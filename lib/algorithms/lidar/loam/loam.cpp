// loam: LOAM-style LiDAR odometry and mapping (odometry.hpp), one LiDAR in, T_world_body per scan out.
#include "algorithm/registry.hpp"
#include "algorithms/lidar/loam/odometry.hpp"
#include "algorithms/lidar/params.hpp"

namespace slamfuse::algorithms::loam {
namespace {

using LoamParams = lidar::LidarParams<LoamConfig>;
using algorithm::field;

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<LoamParams>(
    "loam",
    "LOAM LiDAR odometry and mapping: edge and planar features per ring, point-to-line and point-to-plane "
    "Gauss-Newton against a local feature map",
    {{stream::SensorKind::Lidar, true,
      "one LiDAR (rings from the ring field or the elevation; per-point times enable deskewing)"}},
    lidar::lidar_table<LoamConfig>(
        "loam", "metres; farther points are dropped, and map points farther from the sensor")
        .flag("deskew", field(&LoamParams::odometry, &LoamConfig::deskew),
              "motion-compensate scans that carry per-point times")
        .integer("deskew_passes", field(&LoamParams::odometry, &LoamConfig::deskew_passes),
                 algorithm::at_least(0), "deskew and register again with the registered step's velocity")
        .number("edge_voxel", field(&LoamParams::odometry, &LoamConfig::edge_voxel), algorithm::above(0),
                "metres; one edge point per voxel, in the scan and in the map")
        .number("plane_voxel", field(&LoamParams::odometry, &LoamConfig::plane_voxel), algorithm::above(0),
                "metres; one planar point per voxel, in the scan and in the map")
        .integer("edges_per_sector",
                 field(&LoamParams::odometry, &LoamConfig::features, &FeatureConfig::edges_per_sector),
                 algorithm::at_least(1), "most edge points per ring sector (6 sectors a ring)")
        .integer("planes_per_sector",
                 field(&LoamParams::odometry, &LoamConfig::features, &FeatureConfig::planes_per_sector),
                 algorithm::at_least(1), "most planar points per ring sector")
        .number("edge_threshold",
                field(&LoamParams::odometry, &LoamConfig::features, &FeatureConfig::edge_threshold),
                algorithm::at_least(0), "smoothness c above which a point may be an edge")
        .number("plane_threshold",
                field(&LoamParams::odometry, &LoamConfig::features, &FeatureConfig::plane_threshold),
                algorithm::at_least(0), "smoothness c below which a point may be planar")
        .integer(
            "iterations",
            field(&LoamParams::odometry, &LoamConfig::registration, &RegistrationSettings::max_iterations),
            algorithm::at_least(1), "most Gauss-Newton iterations a scan (correspondences found anew each)")
        .choice("rings", field(&LoamParams::odometry, &LoamConfig::rings, &RingSpec::use_field),
                std::vector<std::pair<std::string, bool>>{{"field", true}, {"elevation", false}},
                "field: the stream's ring field when it has one, else from the elevation; elevation: always "
                "from the elevation (beams and fov of the sensor description)")
        .check([](const LoamParams& p) {
            if (!(p.odometry.features.edge_threshold >= p.odometry.features.plane_threshold))
                throw UsageError("loam: need plane_threshold <= edge_threshold");
        }),
    [](const LoamParams& p) {
        return lidar::make_lidar_algorithm(
            [config = p.odometry](const stream::SensorInfo& lidar) {
                LoamConfig c = config;
                c.min_range = std::max(c.min_range, lidar.min_range);
                c.rings.beams = lidar.beams;
                c.rings.fov_up_deg = lidar.fov_up_deg;
                c.rings.fov_down_deg = lidar.fov_down_deg;
                return std::make_unique<LoamOdometry>(c);
            },
            p.vertical_correction);
    }));

} // namespace
} // namespace slamfuse::algorithms::loam
