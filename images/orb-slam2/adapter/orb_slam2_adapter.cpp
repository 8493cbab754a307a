// The ORB-SLAM2 adapter: ORB_SLAM2::System (raulmur/ORB_SLAM2 f2e6f51, GPLv3) with its viewer off, served
// over slamfuse's adapter protocol as the algorithm `orb-slam2`.
// - init(): the mode from the stream's sensors (a depth image registered to a camera: RGB-D, else a stereo
//   pair: stereo, else monocular; or the `mode` parameter), the settings YAML that upstream's examples
//   read written from the sensor descriptions (intrinsics, radtan distortion, bf, fps, depth scale), and
//   System(vocabulary, settings, sensor, no viewer).
// - process(): the records of one frame gathered, then TrackRGBD / TrackStereo / TrackMonocular. Tcw is
//   camera-from-world, the world being the first keyframe's camera; the answer is
//   T_world_body = T_body_camera Tcw^-1 T_body_camera^-1. An empty Tcw (not initialised or lost) gives a
//   tracking-lost event; the tracker's state going to OK gives initialised / relocalised, a new keyframe
//   in the map a keyframe event, System::MapChanged() (a loop corrected, or its global BA done) loop-closed.
// - A stereo pair that is not already rectified is rectified as upstream's stereo_euroc example does it
//   (cv::stereoRectify, zero disparity at infinity, alpha 0, cv::initUndistortRectifyMap): ORB-SLAM2 takes
//   rectified pairs only; the rectified left camera is then the camera whose pose is tracked.
// - finish(): Shutdown(), then every tracked frame's pose as System::SaveTrajectoryTUM computes it (the
//   pose relative to its reference keyframe, composed with that keyframe's optimised pose, the world
//   moved to the first keyframe), also for monocular: the final trajectory.
// ORB-SLAM2 writes its progress to std::cout, which is redirected to stderr: stdout is the protocol's.
#include "algorithm/registry.hpp"
#include "algorithm/visual_rig.hpp"
#include "run/adapter.hpp"
#include "stream/eigen_pose.hpp"
#include "stream/opencv.hpp"

#include "KeyFrame.h"
#include "Map.h"
#include "System.h"
#include "Tracking.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <unistd.h>

using namespace slamfuse;

namespace {

using Mode = algorithm::VisualMode;

struct Config {
    Mode mode = Mode::Auto;
    std::string vocabulary = "/opt/orb-slam2/Vocabulary/ORBvoc.txt";
    std::optional<double> features;  // ORBextractor.nFeatures; auto: 1000 (TUM files), 1200 stereo (EuRoC)
    double scale_factor = 1.2;       // ORBextractor.scaleFactor
    int levels = 8;                  // ORBextractor.nLevels
    int ini_fast = 20, min_fast = 7; // ORBextractor.iniThFAST, minThFAST
    double rgbd_bf = 40.0;           // Camera.bf of RGB-D (upstream's TUM files): fx times a virtual baseline
    std::optional<double>
        th_depth; // ThDepth (close points: nearer than it in baselines); auto: 40, 35 stereo
};

/// cv::Mat (CV_32F or CV_64F, 4x4) as an isometry.
Eigen::Isometry3d to_isometry(const cv::Mat& T) {
    cv::Mat d;
    T.convertTo(d, CV_64F);
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            out.matrix()(r, c) = d.at<double>(r, c);
    return out;
}

cv::Matx33d camera_matrix(const stream::SensorInfo& s) {
    return {s.intrinsics[0], 0, s.intrinsics[2], 0, s.intrinsics[1], s.intrinsics[3], 0, 0, 1};
}

/// k1 k2 p1 p2 k3 of a pinhole camera (ORB-SLAM2's, and OpenCV's, radtan model); throws otherwise.
std::array<double, 5> radtan(const stream::SensorInfo& s) {
    if (!s.camera_model.empty() && s.camera_model != "pinhole")
        throw std::invalid_argument("ORB-SLAM2 takes pinhole cameras; " + s.name + " is " + s.camera_model);
    if (!(s.intrinsics[0] > 0 && s.intrinsics[1] > 0 && s.width > 0 && s.height > 0))
        throw std::invalid_argument("camera " + s.name + " has no intrinsics or size");
    std::array<double, 5> d{};
    if (s.distortion_model.empty() || s.distortion_model == "none") return d;
    if (s.distortion_model != "radtan" || s.distortion.size() < 4 || s.distortion.size() > 5)
        throw std::invalid_argument("ORB-SLAM2 knows radtan distortion (k1 k2 p1 p2 [k3]); camera " + s.name +
                                    " has " + s.distortion_model);
    std::copy(s.distortion.begin(), s.distortion.end(), d.begin());
    return d;
}

/// Gray 8-bit or colour 8-bit image ORB-SLAM2 takes (it converts colour with Camera.RGB itself).
cv::Mat to_camera_image(const stream::Image& image) {
    const cv::Mat m = stream::as_mat(image);
    if (image.format == stream::PixelFormat::Mono16) {
        cv::Mat g;
        m.convertTo(g, CV_8U, 1.0 / 256);
        return g;
    }
    if (image.format == stream::PixelFormat::Mono8 || image.format == stream::PixelFormat::Rgb8 ||
        image.format == stream::PixelFormat::Bgr8)
        return m.clone();
    throw std::invalid_argument("not a camera image format");
}

/// Tracker states (Tracking::eTrackingState) by name.
std::string state_name(int state) {
    switch (state) {
    case ORB_SLAM2::Tracking::SYSTEM_NOT_READY:
        return "system not ready";
    case ORB_SLAM2::Tracking::NO_IMAGES_YET:
        return "no images yet";
    case ORB_SLAM2::Tracking::NOT_INITIALIZED:
        return "not initialised";
    case ORB_SLAM2::Tracking::OK:
        return "ok";
    case ORB_SLAM2::Tracking::LOST:
        return "lost";
    }
    return "state " + std::to_string(state);
}

class OrbSlam2Adapter final : public algorithm::Algorithm {
  public:
    explicit OrbSlam2Adapter(Config config) : config_(std::move(config)) {}

    ~OrbSlam2Adapter() override {
        std::error_code ignored;
        if (!settings_.empty()) std::filesystem::remove(settings_, ignored);
    }

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        const algorithm::VisualRig rig = algorithm::choose_visual_rig(sensors, config_.mode);
        mode_ = rig.mode;
        Settings s;
        const stream::SensorInfo& left = *rig.camera;
        left_id_ = left.id;
        width_ = left.width, height_ = left.height;
        T_body_camera_ = stream::to_isometry(left.T_body_sensor);
        s.fps = left.rate_hz;
        s.rgb = left.format == stream::PixelFormat::Bgr8 ? 0 : 1;
        if (mode_ == Mode::Stereo) {
            second_id_ = rig.second->id;
            rectify(left, *rig.second, s);
        } else {
            s.K = camera_matrix(left);
            s.distortion = radtan(left);
        }
        if (mode_ == Mode::Rgbd) {
            const stream::SensorInfo& depth = *rig.second;
            second_id_ = depth.id;
            depth_scale_ = depth.depth_scale;
            if (depth.format == stream::PixelFormat::Depth16 && !(depth_scale_ > 0))
                throw std::invalid_argument("the 16-bit depth sensor has no depth scale");
            s.depth_map_factor = depth.format == stream::PixelFormat::Depth16 ? depth_scale_ : 1.0;
            s.bf = config_.rgbd_bf;
        }
        s.features = static_cast<int>(config_.features.value_or(mode_ == Mode::Stereo ? 1200 : 1000));
        write_settings(s);

        if (access(config_.vocabulary.c_str(), R_OK) != 0) // System would exit(-1) on it
            throw std::invalid_argument("no readable vocabulary at " + config_.vocabulary);
        std::cout.rdbuf(std::cerr.rdbuf());
        const auto sensor = mode_ == Mode::Rgbd     ? ORB_SLAM2::System::RGBD
                            : mode_ == Mode::Stereo ? ORB_SLAM2::System::STEREO
                                                    : ORB_SLAM2::System::MONOCULAR;
        system_ = std::make_unique<ORB_SLAM2::System>(config_.vocabulary, settings_, sensor, false);
    }

    algorithm::Output process(const stream::Record& record) override {
        const std::uint16_t id = record.header.sensor_id;
        if (id != left_id_ && (mode_ == Mode::Mono || id != second_id_)) return {};
        algorithm::Output out;
        if (record.header.frame_id != frame_) {
            if (!left_.empty() || !second_.empty())
                lost(out, "frame " + std::to_string(frame_) + " is incomplete");
            frame_ = record.header.frame_id;
            left_.release(), second_.release();
        }
        const stream::Image image = stream::decode<stream::Image>(record);
        if (image.width != width_ || image.height != height_) {
            lost(out, "image of sensor " + std::to_string(id) + " is not the described size");
            left_.release(), second_.release();
            frame_ = stream::kNoFrame;
            return out;
        }
        if (id == left_id_)
            left_ = to_camera_image(image);
        else if (mode_ == Mode::Rgbd)
            second_ = depth_in_settings_units(image);
        else
            second_ = to_camera_image(image);
        if (left_.empty() || (mode_ != Mode::Mono && second_.empty())) return out;
        track(record.header.stamp_ns, out);
        left_.release(), second_.release();
        frame_ = stream::kNoFrame;
        return out;
    }

    std::vector<algorithm::FinalPose> finish() override {
        if (!system_) return {};
        system_->Shutdown();
        ORB_SLAM2::Tracking& tracker = *system_->GetTracker();
        std::vector<ORB_SLAM2::KeyFrame*> keyframes = system_->GetMap()->GetAllKeyFrames();
        if (keyframes.empty()) return {};
        std::sort(keyframes.begin(), keyframes.end(), ORB_SLAM2::KeyFrame::lId);
        const cv::Mat Two = keyframes.front()->GetPoseInverse();
        std::vector<algorithm::FinalPose> poses;
        auto reference = tracker.mlpReferences.begin();
        auto time = tracker.mlFrameTimes.begin();
        auto was_lost = tracker.mlbLost.begin();
        for (auto relative = tracker.mlRelativeFramePoses.begin();
             relative != tracker.mlRelativeFramePoses.end(); ++relative, ++reference, ++time, ++was_lost) {
            if (*was_lost) continue;
            ORB_SLAM2::KeyFrame* keyframe = *reference;
            cv::Mat Trw = cv::Mat::eye(4, 4, CV_32F);
            while (keyframe->isBad()) { // culled: up the spanning tree
                Trw = Trw * keyframe->mTcp;
                keyframe = keyframe->GetParent();
            }
            const cv::Mat Tcw = *relative * (Trw * keyframe->GetPose() * Two);
            const auto frame = frames_.find(*time);
            if (frame == frames_.end()) continue;
            poses.push_back({frame->second.first, frame->second.second, body_pose(Tcw)});
        }
        return poses;
    }

  private:
    struct Settings {
        cv::Matx33d K;
        std::array<double, 5> distortion{};
        double bf = 0, fps = 0, depth_map_factor = 0;
        int rgb = 1, features = 1000;
    };

    // Rectification as in upstream's Examples/Stereo/stereo_euroc.cc (LEFT.R/P, RIGHT.R/P there).
    void rectify(const stream::SensorInfo& left, const stream::SensorInfo& right, Settings& s) {
        if (right.width != left.width || right.height != left.height)
            throw std::invalid_argument("the stereo pair's cameras differ in size");
        const std::array<double, 5> dl = radtan(left), dr = radtan(right);
        // T_right_left: the left camera's frame in the right camera's.
        const Eigen::Isometry3d T_rl =
            stream::to_isometry(right.T_body_sensor).inverse() * stream::to_isometry(left.T_body_sensor);
        const cv::Matx33d Kl = camera_matrix(left), Kr = camera_matrix(right);
        const bool rectified = dl == std::array<double, 5>{} && dr == std::array<double, 5>{} && Kl == Kr &&
                               T_rl.linear().isIdentity(1e-9) && std::abs(T_rl.translation().y()) < 1e-9 &&
                               std::abs(T_rl.translation().z()) < 1e-9 && T_rl.translation().x() < 0;
        if (rectified) {
            s.K = Kl;
            s.bf = Kl(0, 0) * -T_rl.translation().x();
            return;
        }
        cv::Matx33d R;
        cv::Vec3d t;
        for (int r = 0; r < 3; ++r) {
            t[r] = T_rl.translation()[r];
            for (int c = 0; c < 3; ++c)
                R(r, c) = T_rl.linear()(r, c);
        }
        const cv::Size size(static_cast<int>(left.width), static_cast<int>(left.height));
        cv::Mat R1, R2, P1, P2, Q;
        cv::stereoRectify(Kl, dl, Kr, dr, size, R, t, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
        cv::initUndistortRectifyMap(Kl, dl, R1, P1.colRange(0, 3), size, CV_32F, map_left_[0], map_left_[1]);
        cv::initUndistortRectifyMap(Kr, dr, R2, P2.colRange(0, 3), size, CV_32F, map_right_[0],
                                    map_right_[1]);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                s.K(r, c) = P1.at<double>(r, c);
        s.bf = -P2.at<double>(0, 3);
        // The rectified left camera: x_rect = R1 x_left, so T_body_rect = T_body_left R1^T.
        Eigen::Isometry3d T_left_rect = Eigen::Isometry3d::Identity();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                T_left_rect.linear()(r, c) = R1.at<double>(c, r);
        T_body_camera_ = T_body_camera_ * T_left_rect;
    }

    void write_settings(const Settings& s) {
        settings_ = (std::filesystem::temp_directory_path() /
                     ("orb-slam2-settings-" + std::to_string(getpid()) + ".yaml"))
                        .string();
        std::ofstream f(settings_);
        f.precision(17);
        f << "%YAML:1.0\n"
          << "Camera.fx: " << s.K(0, 0) << "\nCamera.fy: " << s.K(1, 1) << "\nCamera.cx: " << s.K(0, 2)
          << "\nCamera.cy: " << s.K(1, 2) << "\nCamera.k1: " << s.distortion[0]
          << "\nCamera.k2: " << s.distortion[1] << "\nCamera.p1: " << s.distortion[2]
          << "\nCamera.p2: " << s.distortion[3] << "\nCamera.k3: " << s.distortion[4]
          << "\nCamera.width: " << width_ << "\nCamera.height: " << height_ << "\nCamera.fps: " << s.fps
          << "\nCamera.bf: " << s.bf << "\nCamera.RGB: " << s.rgb
          << "\nThDepth: " << config_.th_depth.value_or(mode_ == Mode::Stereo ? 35.0 : 40.0)
          << "\nDepthMapFactor: " << s.depth_map_factor << "\nORBextractor.nFeatures: " << s.features
          << "\nORBextractor.scaleFactor: " << config_.scale_factor
          << "\nORBextractor.nLevels: " << config_.levels << "\nORBextractor.iniThFAST: " << config_.ini_fast
          << "\nORBextractor.minThFAST: " << config_.min_fast << "\n";
        if (!f) throw std::runtime_error("cannot write the settings file " + settings_);
    }

    /// The depth image in the units of the settings' DepthMapFactor (the described depth scale), as float:
    /// a record whose own depth scale differs is rescaled to it.
    cv::Mat depth_in_settings_units(const stream::Image& image) const {
        const cv::Mat m = stream::as_mat(image);
        cv::Mat d;
        const double scale =
            image.format == stream::PixelFormat::Depth16 && image.depth_scale > 0 && depth_scale_ > 0
                ? depth_scale_ / image.depth_scale
                : 1.0;
        m.convertTo(d, CV_32F, scale);
        return d;
    }

    void track(std::int64_t stamp_ns, algorithm::Output& out) {
        const double t = static_cast<double>(stamp_ns) * 1e-9;
        frames_[t] = {frame_, stamp_ns};
        cv::Mat Tcw;
        if (mode_ == Mode::Rgbd)
            Tcw = system_->TrackRGBD(left_, second_, t);
        else if (mode_ == Mode::Stereo) {
            if (!map_left_[0].empty()) {
                cv::Mat l, r;
                cv::remap(left_, l, map_left_[0], map_left_[1], cv::INTER_LINEAR);
                cv::remap(second_, r, map_right_[0], map_right_[1], cv::INTER_LINEAR);
                left_ = l, second_ = r;
            }
            Tcw = system_->TrackStereo(left_, second_, t);
        } else
            Tcw = system_->TrackMonocular(left_, t);
        const int state = system_->GetTrackingState();
        if (state == ORB_SLAM2::Tracking::OK && last_state_ != ORB_SLAM2::Tracking::OK)
            out.events.push_back(
                {initialised_ ? stream::EventKind::Relocalised : stream::EventKind::Initialised,
                 "ORB-SLAM2's tracker: " + state_name(last_state_) + " -> ok"});
        if (state == ORB_SLAM2::Tracking::OK) initialised_ = true;
        last_state_ = state;
        const long keyframes = static_cast<long>(system_->GetMap()->KeyFramesInMap());
        if (keyframes > keyframes_)
            out.events.push_back(
                {stream::EventKind::Keyframe, std::to_string(keyframes) + " keyframes in the map"});
        keyframes_ = keyframes;
        if (system_->MapChanged())
            out.events.push_back(
                {stream::EventKind::LoopClosed,
                 "ORB-SLAM2's map changed: a loop corrected, or its global bundle adjustment done"});
        if (Tcw.empty())
            lost(out, "ORB-SLAM2's tracker: " + state_name(state));
        else
            out.pose = body_pose(Tcw);
    }

    static void lost(algorithm::Output& out, std::string why) {
        out.events.push_back({stream::EventKind::TrackingLost, std::move(why)});
    }

    stream::Pose body_pose(const cv::Mat& Tcw) const {
        return stream::to_pose(stream::body_motion(T_body_camera_, to_isometry(Tcw).inverse()));
    }

    Config config_;
    Mode mode_ = Mode::Auto;
    std::uint16_t left_id_ = stream::kNoSensor, second_id_ = stream::kNoSensor;
    std::uint32_t width_ = 0, height_ = 0;
    double depth_scale_ = 0;
    Eigen::Isometry3d T_body_camera_ = Eigen::Isometry3d::Identity();
    cv::Mat map_left_[2], map_right_[2];
    std::string settings_;
    std::unique_ptr<ORB_SLAM2::System> system_;
    std::map<double, std::pair<std::uint64_t, std::int64_t>> frames_; // ORB-SLAM2's time -> frame, stamp
    std::uint64_t frame_ = stream::kNoFrame;
    cv::Mat left_, second_;
    int last_state_ = ORB_SLAM2::Tracking::NO_IMAGES_YET;
    bool initialised_ = false;
    long keyframes_ = 0;
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<Config>(
    "orb-slam2", "ORB-SLAM2 itself (raulmur/ORB_SLAM2 f2e6f51 in its own image): RGB-D, stereo or monocular",
    {{stream::SensorKind::Camera, true,
      "a pinhole camera, radtan or no distortion (mono8, mono16, rgb8, bgr8)"},
     {stream::SensorKind::Depth, false, "a depth image registered to the camera (RGB-D mode)"},
     {stream::SensorKind::StereoPair, false, "a stereo pair of two cameras (stereo mode)"}},
    algorithm::ParamTable<Config>()
        .choice("mode", &Config::mode, algorithm::visual_mode_names(), algorithm::kVisualModeHelp)
        .text("vocabulary", &Config::vocabulary, "the ORB vocabulary (DBoW2 text format) inside the image")
        .number_or_auto("features", &Config::features, algorithm::between(50, 20000),
                        "ORBextractor.nFeatures; auto: 1000, 1200 for stereo (upstream's TUM, EuRoC files)")
        .number("scale_factor", &Config::scale_factor, algorithm::above_up_to(1, 2),
                "ORBextractor.scaleFactor")
        .integer("levels", &Config::levels, algorithm::between(1, 16), "ORBextractor.nLevels")
        .integer("ini_fast", &Config::ini_fast, algorithm::at_least(1), "ORBextractor.iniThFAST")
        .integer("min_fast", &Config::min_fast, algorithm::at_least(1), "ORBextractor.minThFAST")
        .number("rgbd_bf", &Config::rgbd_bf, algorithm::above(0),
                "Camera.bf for RGB-D: fx times a virtual baseline (upstream's TUM files: 40)")
        .number_or_auto("th_depth", &Config::th_depth, algorithm::above(0),
                        "ThDepth: points nearer than this many baselines are close; auto: 40, 35 for stereo "
                        "(upstream's TUM, EuRoC files)"),
    [](const Config& c) { return std::make_unique<OrbSlam2Adapter>(c); }));

} // namespace

int main(int argc, char** argv) {
    return run::adapter_main("orb-slam2-adapter", argc, argv);
}
