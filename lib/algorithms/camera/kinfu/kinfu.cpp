// kinfu: dense RGB-D fusion (fusion.hpp): depth registered to a camera in, T_world_body per frame out.
#include "algorithms/camera/kinfu/fusion.hpp"
#include "cli/cli.hpp"
#include "run/registry.hpp"

namespace slamfuse::algorithms::kinfu {
namespace {

// The registration below still names these rgbd:: (their namespace before the family layout).
namespace rgbd {
using camera::make_rgbd_algorithm;
using camera::rgbd_sensor_needs;
using camera::RgbdCamera;
using kinfu::check;
using kinfu::Fusion;
using kinfu::FusionConfig;
} // namespace rgbd

SLAMFUSE_REGISTER_ALGORITHM(run::AlgorithmInfo{
    .name = "kinfu",
    .summary = "KinectFusion on the CPU: TSDF volume, ICP against the raycast model (OpenCV's pieces)",
    .sensors = rgbd::rgbd_sensor_needs(),
    .params = {{"volume_size", "3",
                "metres, edge of the TSDF cube (centred at the first frame's median depth)"},
               {"resolution", "128", "voxels along each edge of the cube"},
               {"trunc_dist", "0.05", "metres, TSDF truncation distance (at least two voxels)"},
               {"max_weight", "64", "frames a voxel averages at most"},
               {"max_depth", "4", "metres; further depth is neither fused nor tracked"},
               {"icp_dist", "0.1", "metres, ICP correspondence distance"},
               {"icp_points", "0.1", "share of the pixels ICP uses per pyramid level"},
               {"max_translation", "0.2", "metres a frame beyond which ICP's result is a failure"},
               {"max_rotation", "20", "degrees a frame beyond which ICP's result is a failure"},
               {"min_valid_depth", "0.10", "share of pixels with depth a frame needs"},
               {"min_model", "0.10", "share of the view the raycast model must cover to track against"},
               {"max_lost", "10", "consecutive lost frames after which the volume starts afresh"},
               {"track_level", "1",
                "raycast and ICP on the image halved this many times (0: full size, 2: quarter)"}},
    .make =
        [](const run::Params& p) {
            rgbd::FusionConfig c;
            c.volume_size = p.number("volume_size");
            c.resolution = static_cast<int>(p.integer("resolution"));
            c.trunc_dist = p.number("trunc_dist");
            c.max_weight = static_cast<int>(p.integer("max_weight"));
            c.max_depth = p.number("max_depth");
            c.icp_dist = p.number("icp_dist");
            c.icp_points = p.number("icp_points");
            c.max_translation = p.number("max_translation");
            c.max_rotation_deg = p.number("max_rotation");
            c.min_valid_depth = p.number("min_valid_depth");
            c.min_model = p.number("min_model");
            c.max_lost = static_cast<int>(p.integer("max_lost"));
            c.track_level = static_cast<int>(p.integer("track_level"));
            try {
                rgbd::check(c);
            } catch (const std::invalid_argument& e) {
                throw cli::UsageError(e.what());
            }
            return rgbd::make_rgbd_algorithm(
                [c](const rgbd::RgbdCamera& camera) { return std::make_unique<rgbd::Fusion>(c, camera); });
        },
});

} // namespace
} // namespace slamfuse::algorithms::kinfu
