// orb: sparse ORB-feature visual odometry with a local map (odometry.hpp), RGB-D, stereo or monocular by
// the sensors in the stream. This file turns records into frames and poses into T_world_body.
#include "algorithm/registry.hpp"
#include "algorithms/camera/orb/camera.hpp"
#include "algorithms/camera/orb/odometry.hpp"
#include "errors/errors.hpp"
#include "geometry/se3.hpp"
#include "stream/opencv.hpp"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace slamfuse::algorithms::orb {
namespace {

using orb::Mode;

/// Gray 8-bit view (or converted copy) of a camera image.
cv::Mat to_gray(const stream::Image& image) {
    const cv::Mat m = stream::as_mat(image);
    cv::Mat g;
    switch (image.format) {
    case stream::PixelFormat::Mono8:
        return m.clone();
    case stream::PixelFormat::Mono16:
        m.convertTo(g, CV_8U, 1.0 / 256);
        return g;
    case stream::PixelFormat::Rgb8:
        cv::cvtColor(m, g, cv::COLOR_RGB2GRAY);
        return g;
    case stream::PixelFormat::Bgr8:
        cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
        return g;
    default:
        throw std::invalid_argument("not a camera image format");
    }
}

class Orb final : public algorithm::Algorithm {
  public:
    explicit Orb(const OrbConfig& config) : config_(config), extractor_(config) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        const algorithm::VisualRig rig = algorithm::choose_visual_rig(sensors, config_.mode);
        mode_ = rig.mode;
        left_id_ = rig.camera->id;
        if (mode_ == Mode::Stereo) {
            stereo_ = orb::make_stereo_rig(*rig.camera, *rig.second);
            second_id_ = rig.second->id;
            rig_camera_ = stereo_.camera;
            T_body_camera_ = stereo_.T_body_camera;
        } else {
            mono_ = orb::make_mono_rig(*rig.camera);
            if (mode_ == Mode::Rgbd) second_id_ = rig.second->id, depth_scale_ = rig.second->depth_scale;
            rig_camera_ = mono_.camera;
            T_body_camera_ = mono_.T_body_camera;
        }
        const double bf = mode_ == Mode::Stereo ? stereo_.camera.fx * stereo_.baseline
                          : mode_ == Mode::Rgbd ? rig_camera_.fx * config_.rgbd_baseline
                                                : 0.0;
        odometry_.emplace(config_, rig_camera_, extractor_.level_sigma(), bf, mode_ == Mode::Mono);
    }

    algorithm::Output process(const stream::Record& record) override {
        const std::uint16_t id = record.header.sensor_id;
        if (id != left_id_ && (mode_ == Mode::Mono || id != second_id_)) return {};
        algorithm::Output out;
        if (record.header.frame_id != frame_) {
            if (!left_.empty() || !second_.empty())
                append(out, odometry_->unusable("frame " + std::to_string(frame_) + " is incomplete"));
            frame_ = record.header.frame_id;
            left_.release(), second_.release();
        }
        const stream::Image image = stream::decode<stream::Image>(record);
        if (image.width != static_cast<std::uint32_t>(rig_camera_.width) ||
            image.height != static_cast<std::uint32_t>(rig_camera_.height)) {
            append(out, odometry_->unusable("image of sensor " + std::to_string(id) +
                                            " is not the described size"));
            left_.release(), second_.release();
            frame_ = stream::kNoFrame;
            return out;
        }
        if (id == left_id_)
            left_ = to_gray(image);
        else if (mode_ == Mode::Rgbd) {
            second_ = stream::as_mat(image).clone();
            if (image.format == stream::PixelFormat::Depth16 && image.depth_scale > 0)
                depth_scale_ = image.depth_scale;
        } else
            second_ = to_gray(image);
        if (left_.empty() || (mode_ != Mode::Mono && second_.empty())) return out;
        append(out, track());
        left_.release(), second_.release();
        frame_ = stream::kNoFrame;
        return out;
    }

  private:
    orb::TrackResult track() {
        orb::Frame frame;
        if (mode_ == Mode::Stereo) {
            const cv::Mat l = stereo_.left.apply(left_, cv::INTER_LINEAR),
                          r = stereo_.right.apply(second_, cv::INTER_LINEAR);
            frame = extractor_.extract(l);
            const orb::Frame right = extractor_.extract(r);
            orb::depth_from_stereo(frame, right, l, r, stereo_, config_, extractor_.level_sigma());
        } else {
            frame = extractor_.extract(mono_.undistort.apply(left_, cv::INTER_LINEAR));
            if (mode_ == Mode::Rgbd) {
                if (second_.type() == CV_16UC1 && !(depth_scale_ > 0))
                    return odometry_->unusable("depth image without a depth scale");
                if (cv::countNonZero(second_) == 0)
                    return odometry_->unusable("the depth image has no valid pixel");
                const cv::Mat d = mono_.undistort.apply(second_, cv::INTER_NEAREST);
                orb::depth_from_image(frame, d, depth_scale_, config_.max_depth,
                                      rig_camera_.fx * config_.rgbd_baseline);
            }
        }
        return odometry_->track(std::move(frame));
    }

    void append(algorithm::Output& out, orb::TrackResult r) {
        out.events.insert(out.events.end(), r.events.begin(), r.events.end());
        // T_world_body with the world at the first keyframe's body: T_body_camera T_wc T_camera_body.
        if (r.T_wc) out.pose = geometry::to_stream(T_body_camera_ * *r.T_wc * T_body_camera_.inverse());
    }

    OrbConfig config_;
    orb::Extractor extractor_;
    Mode mode_ = Mode::Auto;
    orb::MonoRig mono_;
    orb::StereoRig stereo_;
    orb::Pinhole rig_camera_;
    Eigen::Isometry3d T_body_camera_ = Eigen::Isometry3d::Identity();
    std::uint16_t left_id_ = stream::kNoSensor, second_id_ = stream::kNoSensor;
    double depth_scale_ = 0;
    std::optional<orb::Odometry> odometry_;
    std::uint64_t frame_ = stream::kNoFrame;
    cv::Mat left_, second_;
};

using algorithm::above;
using algorithm::at_least;
using algorithm::between;

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<OrbConfig>(
    "orb",
    "sparse ORB visual odometry with a local map, PnP + RANSAC, keyframes, windowed bundle adjustment "
    "(Ceres), "
    "relocalisation by place recognition (a bag-of-words vocabulary of its keyframes); RGB-D, stereo or "
    "monocular",
    {{stream::SensorKind::Camera, true, "a pinhole camera (mono8, mono16, rgb8 or bgr8)"},
     {stream::SensorKind::Depth, false, "a depth image registered to the camera (RGB-D mode)"},
     {stream::SensorKind::StereoPair, false, "a stereo pair of two cameras (stereo mode)"}},
    algorithm::ParamTable<OrbConfig>()
        .choice("mode", &OrbConfig::mode, algorithm::visual_mode_names(), algorithm::kVisualModeHelp)
        .integer("features", &OrbConfig::features, between(50, 20000), "ORB features a frame")
        .number("scale_factor", &OrbConfig::scale_factor, algorithm::above_up_to(1, 2),
                "pyramid scale between levels")
        .integer("levels", &OrbConfig::levels, between(1, 16), "pyramid levels")
        .integer("fast_threshold", &OrbConfig::fast_threshold, at_least(1), "FAST corner threshold")
        .integer("match_distance", &OrbConfig::match_distance, between(1, 256),
                 "largest Hamming distance of a match (of 256)")
        .number("search_radius", &OrbConfig::search_radius, above(0),
                "pixels around a predicted projection searched for its match")
        .number("ransac_px", &OrbConfig::ransac_px, above(0),
                "PnP RANSAC inlier threshold, pixels at level 0")
        .integer("min_inliers", &OrbConfig::min_inliers, at_least(6), "fewer PnP inliers: tracking lost")
        .integer("reloc_inliers", &OrbConfig::reloc_inliers, at_least(6),
                 "PnP inliers needed to relocalise against a keyframe (after the matches by projection)")
        .integer("reloc_candidates", &OrbConfig::reloc_candidates, at_least(1),
                 "keyframes tried when relocalising, those of the best place-recognition scores")
        .number("keyframe_ratio", &OrbConfig::keyframe_ratio, algorithm::above_up_to(0, 1),
                "new keyframe when fewer than this share of the reference keyframe's points are tracked")
        .integer("keyframe_interval", &OrbConfig::keyframe_interval, at_least(1),
                 "frames; a keyframe at least this often")
        .integer("local_keyframes", &OrbConfig::local_keyframes, at_least(1),
                 "keyframes whose points form the local map")
        .number("max_depth", &OrbConfig::max_depth, above(0), "metres; RGB-D depth beyond is not mapped")
        .number("stereo_max_depth", &OrbConfig::stereo_max_depth, above(0),
                "baselines; stereo points beyond are not mapped")
        .integer("ba_window", &OrbConfig::ba_window, at_least(0),
                 "keyframes in the sliding-window bundle adjustment (0: none)")
        .integer("ba_iterations", &OrbConfig::ba_iterations, at_least(1),
                 "Levenberg-Marquardt iterations of each bundle adjustment")
        .number("init_parallax_deg", &OrbConfig::init_parallax_deg, above(0),
                "monocular: median parallax needed to initialise (a baseline across the image)")
        .number("init_forward_parallax_deg", &OrbConfig::init_forward_parallax_deg, above(0),
                "monocular: median parallax needed when the baseline is within 30 deg of the optical axis")
        .integer("mono_triangulate_keyframes", &OrbConfig::mono_triangulate_keyframes, at_least(1),
                 "monocular: a keyframe's new points triangulated against this many previous keyframes"),
    [](const OrbConfig& c) { return std::make_unique<Orb>(c); }));

} // namespace
} // namespace slamfuse::algorithms::orb
