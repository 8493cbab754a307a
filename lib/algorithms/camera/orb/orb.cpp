// orb: sparse ORB-feature visual odometry with a local map (odometry.hpp), RGB-D, stereo or monocular by
// the sensors in the stream. This file turns records into frames and poses into T_world_body.
#include "algorithms/camera/orb/camera.hpp"
#include "algorithms/camera/orb/odometry.hpp"
#include "cli/cli.hpp"
#include "geometry/se3.hpp"
#include "run/registry.hpp"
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

class Orb final : public run::Algorithm {
  public:
    explicit Orb(const orb::OrbConfig& config) : config_(config), extractor_(config) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        std::vector<const stream::SensorInfo*> cameras, depths, pairs;
        for (const auto& [id, s] : sensors) {
            if (s.kind == stream::SensorKind::Camera) cameras.push_back(&s);
            if (s.kind == stream::SensorKind::Depth) depths.push_back(&s);
            if (s.kind == stream::SensorKind::StereoPair) pairs.push_back(&s);
        }
        const auto camera = [&](std::uint16_t id) -> const stream::SensorInfo* {
            const auto it = sensors.find(id);
            return it != sensors.end() && it->second.kind == stream::SensorKind::Camera ? &it->second
                                                                                        : nullptr;
        };
        const stream::SensorInfo* depth = nullptr;
        for (const auto* d : depths)
            if (!depth && d->members.size() == 1 && camera(d->members[0])) depth = d;
        const stream::SensorInfo* pair = nullptr;
        for (const auto* p : pairs)
            if (!pair && p->members.size() == 2 && camera(p->members[0]) && camera(p->members[1])) pair = p;
        mode_ = config_.mode;
        if (mode_ == Mode::Auto) mode_ = depth ? Mode::Rgbd : pair ? Mode::Stereo : Mode::Mono;
        if (cameras.empty()) throw std::invalid_argument("no camera in the stream");
        if (mode_ == Mode::Rgbd) {
            if (!depth) throw std::invalid_argument("mode=rgbd needs a depth sensor registered to a camera");
            const stream::SensorInfo& cam = *camera(depth->members[0]);
            if (depth->width != cam.width || depth->height != cam.height)
                throw std::invalid_argument("the depth image is not the size of its camera's");
            mono_ = orb::make_mono_rig(cam);
            left_id_ = cam.id, second_id_ = depth->id;
            depth_scale_ = depth->depth_scale;
            rig_camera_ = mono_.camera;
            T_body_camera_ = mono_.T_body_camera;
        } else if (mode_ == Mode::Stereo) {
            if (!pair) throw std::invalid_argument("mode=stereo needs a stereo-pair sensor of two cameras");
            stereo_ = orb::make_stereo_rig(*camera(pair->members[0]), *camera(pair->members[1]));
            left_id_ = pair->members[0], second_id_ = pair->members[1];
            rig_camera_ = stereo_.camera;
            T_body_camera_ = stereo_.T_body_camera;
        } else {
            const stream::SensorInfo& cam = pair ? *camera(pair->members[0]) : *cameras.front();
            mono_ = orb::make_mono_rig(cam);
            left_id_ = cam.id;
            rig_camera_ = mono_.camera;
            T_body_camera_ = mono_.T_body_camera;
        }
        const double bf = mode_ == Mode::Stereo ? stereo_.camera.fx * stereo_.baseline
                          : mode_ == Mode::Rgbd ? rig_camera_.fx * config_.rgbd_baseline
                                                : 0.0;
        odometry_.emplace(config_, rig_camera_, extractor_.level_sigma(), bf, mode_ == Mode::Mono);
    }

    run::Output process(const stream::Record& record) override {
        const std::uint16_t id = record.header.sensor_id;
        if (id != left_id_ && (mode_ == Mode::Mono || id != second_id_)) return {};
        run::Output out;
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

    void append(run::Output& out, orb::TrackResult r) {
        out.events.insert(out.events.end(), r.events.begin(), r.events.end());
        // T_world_body with the world at the first keyframe's body: T_body_camera T_wc T_camera_body.
        if (r.T_wc) out.pose = geometry::to_stream(T_body_camera_ * *r.T_wc * T_body_camera_.inverse());
    }

    orb::OrbConfig config_;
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

SLAMFUSE_REGISTER_ALGORITHM(run::AlgorithmInfo{
    .name = "orb",
    .summary = "sparse ORB visual odometry with a local map, PnP + RANSAC, keyframes, windowed bundle "
               "adjustment (Ceres), relocalisation; RGB-D, stereo or monocular",
    .sensors = {{stream::SensorKind::Camera, true, "a pinhole camera (mono8, mono16, rgb8 or bgr8)"},
                {stream::SensorKind::Depth, false, "a depth image registered to the camera (RGB-D mode)"},
                {stream::SensorKind::StereoPair, false, "a stereo pair of two cameras (stereo mode)"}},
    .params = {{"mode", "auto",
                "rgbd, stereo, mono, or auto: rgbd with a depth sensor, else stereo with a pair, else mono"},
               {"features", "1000", "ORB features a frame"},
               {"scale_factor", "1.2", "pyramid scale between levels"},
               {"levels", "8", "pyramid levels"},
               {"fast_threshold", "20", "FAST corner threshold"},
               {"match_distance", "60", "largest Hamming distance of a match (of 256)"},
               {"search_radius", "15", "pixels around a predicted projection searched for its match"},
               {"ransac_px", "3", "PnP RANSAC inlier threshold, pixels at level 0"},
               {"min_inliers", "20", "fewer PnP inliers: tracking lost"},
               {"reloc_inliers", "30", "inliers needed to relocalise against a keyframe"},
               {"keyframe_ratio", "0.75",
                "new keyframe when fewer than this share of the reference keyframe's points are tracked"},
               {"keyframe_interval", "30", "frames; a keyframe at least this often"},
               {"local_keyframes", "8", "keyframes whose points form the local map"},
               {"max_depth", "30", "metres; RGB-D depth beyond is not mapped"},
               {"stereo_max_depth", "120", "baselines; stereo points beyond are not mapped"},
               {"ba_window", "5", "keyframes in the sliding-window bundle adjustment (0: none)"},
               {"ba_iterations", "10", "Levenberg-Marquardt iterations of each bundle adjustment"},
               {"init_parallax_deg", "1", "monocular: median parallax needed to initialise"}},
    .make =
        [](const run::Params& p) {
            orb::OrbConfig c;
            try {
                c.mode = orb::mode_from_string(p.text("mode"));
            } catch (const std::invalid_argument& e) {
                throw cli::UsageError(e.what());
            }
            c.features = static_cast<int>(p.integer("features"));
            c.scale_factor = p.number("scale_factor");
            c.levels = static_cast<int>(p.integer("levels"));
            c.fast_threshold = static_cast<int>(p.integer("fast_threshold"));
            c.match_distance = static_cast<int>(p.integer("match_distance"));
            c.search_radius = p.number("search_radius");
            c.ransac_px = p.number("ransac_px");
            c.min_inliers = static_cast<int>(p.integer("min_inliers"));
            c.reloc_inliers = static_cast<int>(p.integer("reloc_inliers"));
            c.keyframe_ratio = p.number("keyframe_ratio");
            c.keyframe_interval = static_cast<int>(p.integer("keyframe_interval"));
            c.local_keyframes = static_cast<int>(p.integer("local_keyframes"));
            c.max_depth = p.number("max_depth");
            c.stereo_max_depth = p.number("stereo_max_depth");
            c.ba_window = static_cast<int>(p.integer("ba_window"));
            c.ba_iterations = static_cast<int>(p.integer("ba_iterations"));
            c.init_parallax_deg = p.number("init_parallax_deg");
            if (c.features < 50 || c.features > 20000 || !(c.scale_factor > 1 && c.scale_factor <= 2) ||
                c.levels < 1 || c.levels > 16 || c.fast_threshold < 1 || c.match_distance < 1 ||
                c.match_distance > 256 || !(c.search_radius > 0) || !(c.ransac_px > 0) || c.min_inliers < 6 ||
                c.reloc_inliers < 6 || !(c.keyframe_ratio > 0 && c.keyframe_ratio <= 1) ||
                c.keyframe_interval < 1 || c.local_keyframes < 1 || !(c.max_depth > 0) ||
                !(c.stereo_max_depth > 0) || c.ba_window < 0 || c.ba_iterations < 1 ||
                !(c.init_parallax_deg > 0))
                throw cli::UsageError("orb: a parameter is out of range (see slam-run --list)");
            return std::make_unique<Orb>(c);
        },
});

} // namespace
} // namespace slamfuse::algorithms::orb
