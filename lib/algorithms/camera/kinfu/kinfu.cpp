// kinfu: dense RGB-D fusion (fusion.hpp): depth registered to a camera in, T_world_body per frame out.
#include "algorithms/camera/kinfu/fusion.hpp"
#include "errors/errors.hpp"
#include "algorithm/registry.hpp"

namespace slamfuse::algorithms::kinfu {
namespace {


SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<FusionConfig>(
    "kinfu", "KinectFusion on the CPU: TSDF volume, ICP against the raycast model (OpenCV's pieces)",
    camera::rgbd_sensor_needs(),
    algorithm::ParamTable<FusionConfig>()
        .number("volume_size", &FusionConfig::volume_size, algorithm::above(0),
                "metres, edge of the TSDF cube (centred at the first frame's median depth)")
        .integer("resolution", &FusionConfig::resolution, algorithm::between(16, 1024),
                 "voxels along each edge of the cube")
        .number("trunc_dist", &FusionConfig::trunc_dist, algorithm::above(0),
                "metres, TSDF truncation distance (at least two voxels)")
        .integer("max_weight", &FusionConfig::max_weight, algorithm::at_least(1),
                 "frames a voxel averages at most")
        .number("max_depth", &FusionConfig::max_depth, algorithm::above(0),
                "metres; further depth is neither fused nor tracked")
        .number("icp_dist", &FusionConfig::icp_dist, algorithm::above(0),
                "metres, ICP correspondence distance")
        .number("icp_points", &FusionConfig::icp_points, algorithm::above_up_to(0, 1),
                "share of the pixels ICP uses per pyramid level")
        .number("max_translation", &FusionConfig::max_translation, algorithm::above(0),
                "metres a frame beyond which ICP's result is a failure")
        .number("max_rotation", &FusionConfig::max_rotation_deg, algorithm::above(0),
                "degrees a frame beyond which ICP's result is a failure")
        .number("min_valid_depth", &FusionConfig::min_valid_depth, algorithm::between(0, 1),
                "share of pixels with depth a frame needs")
        .number("min_model", &FusionConfig::min_model, algorithm::between(0, 1),
                "share of the view the raycast model must cover to track against")
        .integer("max_lost", &FusionConfig::max_lost, algorithm::at_least(1),
                 "consecutive lost frames after which the volume starts afresh")
        .integer("track_level", &FusionConfig::track_level, algorithm::between(0, 2),
                 "raycast and ICP on the image halved this many times (0: full size, 2: quarter)")
        .check([](const FusionConfig& c) {
            const double voxel = c.volume_size / c.resolution;
            if (!(c.trunc_dist >= 2 * voxel))
                throw UsageError("kinfu: trunc_dist must be at least two voxels (" +
                                 std::to_string(2 * voxel) + " m)");
        }),
    [](const FusionConfig& c) {
        return camera::make_rgbd_algorithm(
            [c](const camera::RgbdCamera& camera) { return std::make_unique<Fusion>(c, camera); });
    }));

} // namespace
} // namespace slamfuse::algorithms::kinfu
