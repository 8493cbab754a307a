// rgbd-odometry: OpenCV's RGB-D odometry frame to keyframe (odometry.hpp), one camera + registered depth in,
// T_world_body per frame out, with keyframe and tracking-lost events.
#include "algorithms/camera/rgbd_odometry/odometry.hpp"
#include "errors/errors.hpp"
#include "algorithm/registry.hpp"

namespace slamfuse::algorithms::rgbd_odometry {
namespace {


SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<OdometryConfig>(
    "rgbd-odometry", "OpenCV RGB-D odometry (photometric, ICP or both), frame to keyframe",
    camera::rgbd_sensor_needs(),
    algorithm::ParamTable<OdometryConfig>()
        .choice<std::string>(
            "method", &OdometryConfig::method,
            {{"rgbd", "rgbd"}, {"icp", "icp"}, {"fast-icp", "fast-icp"}, {"rgbd-icp", "rgbd-icp"}},
            "rgbd (photometric, cv::rgbd::RgbdOdometry), icp (ICPOdometry), fast-icp "
            "(FastICPOdometry) or rgbd-icp (RgbdICPOdometry)")
        .number("min_depth", &OdometryConfig::min_depth, algorithm::at_least(0),
                "metres; nearer depth is ignored")
        .number("max_depth", &OdometryConfig::max_depth, algorithm::above(0),
                "metres; further depth is ignored")
        .number("max_depth_diff", &OdometryConfig::max_depth_diff, algorithm::above(0),
                "metres; correspondences further apart in depth are rejected")
        .number("max_points_part", &OdometryConfig::max_points_part, algorithm::above_up_to(0, 1),
                "share of the pixels OpenCV uses per pyramid level (rgbd, icp)")
        .number("max_translation", &OdometryConfig::max_translation, algorithm::above(0),
                "metres from the keyframe beyond which a result is a failure")
        .number("max_rotation", &OdometryConfig::max_rotation_deg, algorithm::above(0),
                "degrees from the keyframe beyond which a result is a failure")
        .number("kf_translation", &OdometryConfig::kf_translation, algorithm::at_least(0),
                "metres from the keyframe that make a new keyframe")
        .number("kf_rotation", &OdometryConfig::kf_rotation_deg, algorithm::at_least(0),
                "degrees from the keyframe that make a new keyframe")
        .number("max_jump", &OdometryConfig::max_jump, algorithm::above(0),
                "metres between a result and the constant-velocity prediction beyond which the frame is lost")
        .number("max_jump_rotation", &OdometryConfig::max_jump_deg, algorithm::above(0),
                "degrees between a result and the prediction beyond which it is lost")
        .flag("motion_model", &OdometryConfig::motion_model,
              "predict each frame with the last motion (false: with the last pose)")
        .integer("max_lost", &OdometryConfig::max_lost, algorithm::at_least(1),
                 "consecutive lost frames after which tracking starts afresh")
        .number("min_valid_depth", &OdometryConfig::min_valid_depth, algorithm::between(0, 1),
                "share of pixels with depth a frame needs")
        .number("min_texture", &OdometryConfig::min_texture, algorithm::between(0, 1),
                "share of pixels with an image gradient a frame needs (rgbd, rgbd-icp)")
        .check([](const OdometryConfig& c) {
            if (!(c.max_depth > c.min_depth)) throw UsageError("rgbd-odometry: need min_depth < max_depth");
            if (!(c.max_translation > c.kf_translation) || !(c.max_rotation_deg > c.kf_rotation_deg))
                throw UsageError("rgbd-odometry: need kf_translation < max_translation and kf_rotation < "
                                 "max_rotation");
        }),
    [](const OdometryConfig& c) {
        return camera::make_rgbd_algorithm([c](const camera::RgbdCamera& camera) {
            return std::make_unique<KeyframeOdometry>(c, camera);
        });
    }));

} // namespace
} // namespace slamfuse::algorithms::rgbd_odometry
