// loam: LOAM-style LiDAR odometry and mapping (odometry.hpp), one LiDAR in, T_world_body per scan out.
#include "algorithms/lidar/loam/odometry.hpp"
#include "errors/errors.hpp"
#include "algorithm/registry.hpp"

namespace slamfuse::algorithms::loam {
namespace {

/// The odometry's config, the ring source and the front end's vertical correction (empty: by the sensor).
struct LoamParams {
    LoamConfig odometry;
    std::optional<double> vertical_correction;
};

using algorithm::field;

/// A field of the odometry's config, or of one of its parts.
template <class T> auto odometry(T LoamConfig::*member) {
    return field(&LoamParams::odometry, member);
}
template <class Part, class T> auto odometry(Part LoamConfig::*part, T Part::*member) {
    return [part, member](LoamParams& p) -> T& { return p.odometry.*part.*member; };
}

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<LoamParams>(
    "loam",
    "LOAM LiDAR odometry and mapping: edge and planar features per ring, point-to-line and point-to-plane "
    "Gauss-Newton against a local feature map",
    {{stream::SensorKind::Lidar, true,
      "one LiDAR (rings from the ring field or the elevation; per-point times enable deskewing)"}},
    algorithm::ParamTable<LoamParams>()
        .number("max_range", odometry(&LoamConfig::max_range), algorithm::above(1),
                "metres; farther points are dropped, and map points farther from the sensor")
        .number("min_range", odometry(&LoamConfig::min_range), algorithm::at_least(0),
                "metres; closer points are dropped (also the sensor's own min_range)")
        .flag("deskew", odometry(&LoamConfig::deskew), "motion-compensate scans that carry per-point times")
        .integer("deskew_passes", odometry(&LoamConfig::deskew_passes), algorithm::at_least(0),
                 "deskew and register again with the registered step's velocity")
        .number("edge_voxel", odometry(&LoamConfig::edge_voxel), algorithm::above(0),
                "metres; one edge point per voxel, in the scan and in the map")
        .number("plane_voxel", odometry(&LoamConfig::plane_voxel), algorithm::above(0),
                "metres; one planar point per voxel, in the scan and in the map")
        .integer("edges_per_sector", odometry(&LoamConfig::features, &FeatureConfig::edges_per_sector),
                 algorithm::at_least(1), "most edge points per ring sector (6 sectors a ring)")
        .integer("planes_per_sector",
                 odometry(&LoamConfig::features, &FeatureConfig::planes_per_sector),
                 algorithm::at_least(1), "most planar points per ring sector")
        .number("edge_threshold", odometry(&LoamConfig::features, &FeatureConfig::edge_threshold),
                algorithm::at_least(0), "smoothness c above which a point may be an edge")
        .number("plane_threshold", odometry(&LoamConfig::features, &FeatureConfig::plane_threshold),
                algorithm::at_least(0), "smoothness c below which a point may be planar")
        .integer("iterations",
                 odometry(&LoamConfig::registration, &RegistrationSettings::max_iterations),
                 algorithm::at_least(1),
                 "most Gauss-Newton iterations a scan (correspondences found anew each)")
        .choice("rings", odometry(&LoamConfig::rings, &RingSpec::use_field),
                std::vector<std::pair<std::string, bool>>{{"field", true}, {"elevation", false}},
                "field: the stream's ring field when it has one, else from the elevation; elevation: always "
                "from the elevation (beams and fov of the sensor description)")
        .number_or_auto("vertical_correction", &LoamParams::vertical_correction, algorithm::between(-5, 5),
                        "degrees added to each point's elevation; auto = 0.205 for KITTI's HDL-64E, else 0")
        .check([](const LoamParams& p) {
            if (p.odometry.min_range >= p.odometry.max_range)
                throw UsageError("loam: need min_range < max_range");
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
