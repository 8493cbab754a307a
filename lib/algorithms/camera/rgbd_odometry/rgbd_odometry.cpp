// rgbd-odometry: OpenCV's RGB-D odometry frame to keyframe (odometry.hpp), one camera + registered depth in,
// T_world_body per frame out, with keyframe and tracking-lost events.
#include "algorithms/camera/rgbd_odometry/odometry.hpp"
#include "cli/cli.hpp"
#include "run/registry.hpp"

namespace slamfuse::algorithms::rgbd_odometry {
namespace {

// The registration below still names these rgbd:: (their namespace before the family layout).
namespace rgbd {
using camera::make_rgbd_algorithm;
using camera::rgbd_sensor_needs;
using camera::RgbdCamera;
using rgbd_odometry::check;
using rgbd_odometry::KeyframeOdometry;
using rgbd_odometry::OdometryConfig;
} // namespace rgbd

SLAMFUSE_REGISTER_ALGORITHM(run::AlgorithmInfo{
    .name = "rgbd-odometry",
    .summary = "OpenCV RGB-D odometry (photometric, ICP or both), frame to keyframe",
    .sensors = rgbd::rgbd_sensor_needs(),
    .params =
        {{"method", "rgbd",
          "rgbd (photometric, cv::rgbd::RgbdOdometry), icp (ICPOdometry), fast-icp (FastICPOdometry) or "
          "rgbd-icp (RgbdICPOdometry)"},
         {"min_depth", "0.3", "metres; nearer depth is ignored"},
         {"max_depth", "4", "metres; further depth is ignored"},
         {"max_depth_diff", "0.07", "metres; correspondences further apart in depth are rejected"},
         {"max_points_part", "0.07", "share of the pixels OpenCV uses per pyramid level (rgbd, icp)"},
         {"max_translation", "0.3", "metres from the keyframe beyond which a result is a failure"},
         {"max_rotation", "30", "degrees from the keyframe beyond which a result is a failure"},
         {"kf_translation", "0.10", "metres from the keyframe that make a new keyframe"},
         {"kf_rotation", "8", "degrees from the keyframe that make a new keyframe"},
         {"max_jump", "0.05",
          "metres between a result and the constant-velocity prediction beyond which "
          "the frame is lost"},
         {"max_jump_rotation", "5", "degrees between a result and the prediction beyond which it is lost"},
         {"motion_model", "true", "predict each frame with the last motion (false: with the last pose)"},
         {"max_lost", "10", "consecutive lost frames after which tracking starts afresh"},
         {"min_valid_depth", "0.10", "share of pixels with depth a frame needs"},
         {"min_texture", "0.02", "share of pixels with an image gradient a frame needs (rgbd, rgbd-icp)"}},
    .make =
        [](const run::Params& p) {
            rgbd::OdometryConfig c;
            c.method = p.text("method");
            c.min_depth = p.number("min_depth");
            c.max_depth = p.number("max_depth");
            c.max_depth_diff = p.number("max_depth_diff");
            c.max_points_part = p.number("max_points_part");
            c.max_translation = p.number("max_translation");
            c.max_rotation_deg = p.number("max_rotation");
            c.kf_translation = p.number("kf_translation");
            c.kf_rotation_deg = p.number("kf_rotation");
            c.max_jump = p.number("max_jump");
            c.max_jump_deg = p.number("max_jump_rotation");
            c.motion_model = p.flag("motion_model");
            c.max_lost = static_cast<int>(p.integer("max_lost"));
            c.min_valid_depth = p.number("min_valid_depth");
            c.min_texture = p.number("min_texture");
            try {
                rgbd::check(c);
            } catch (const std::invalid_argument& e) {
                throw cli::UsageError(e.what());
            }
            return rgbd::make_rgbd_algorithm([c](const rgbd::RgbdCamera& camera) {
                return std::make_unique<rgbd::KeyframeOdometry>(c, camera);
            });
        },
});

} // namespace
} // namespace slamfuse::algorithms::rgbd_odometry
