// The LSD-SLAM adapter: lsd_slam::SlamSystem (tum-vision/lsd_slam d1e6f0e, GPLv3, lsd_slam_core built
// without ROS) served over slamfuse's adapter protocol as the algorithm `lsd-slam`, driven as upstream's
// dataset node (src/main_on_images.cpp) drives it:
// - init(): one camera (the lowest sensor id). LSD-SLAM's image pyramid needs width and height divisible
//   by 16, so the undistorted image is cropped to the centred region of the largest such size (cropping
//   keeps fx, fy and every pixel's sampling; only the principal point moves: cx' = cx - x0, cy' = cy - y0;
//   resampling would change the focal lengths and blur the gradients LSD-SLAM tracks). SlamSystem(w, h, K)
//   with its display, debug output and the viewer (Output3DWrapper) off.
// - process(): the image as 8-bit grey (mono16 / 256; rgb, bgr by cv::cvtColor), undistorted (radtan:
//   cv::undistort with the same K), cropped; the first image randomInit (a random depth map, as upstream),
//   every later one trackFrame(blockUntilMapped = true, the dataset node's setting without a rate). The
//   answer is getCurrentPoseEstimate() (camera to world, the world the first camera's frame) when the
//   frame was tracked (its FramePoseStruct is the newest), as T_world_body = T_body_cam T_world_cam
//   T_body_cam^-1; a frame that was not (SlamSystem::trackingIsGood false: lost, relocalising) has no pose,
//   and the change to lost / back to tracking is a tracking-lost / relocalised event.
// - finish(): finalize() (the last constraint search and the pose-graph optimisation), then getAllPoses():
//   every tracked frame's Sim(3) camera-to-world pose through its keyframe's optimised pose, the final
//   trajectory. Monocular: the scale is arbitrary (evaluate with Sim(3)).
// LSD-SLAM prints its progress with printf and std::cout: both go to stderr, stdout is the protocol's.
#include "algorithm/registry.hpp"
#include "run/adapter.hpp"
#include "stream/eigen_pose.hpp"
#include "stream/opencv.hpp"

#include "DataStructures/FramePoseStruct.h"
#include "SlamSystem.h"
#include "util/settings.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <vector>

using namespace slamfuse;

namespace {

struct Config {
    double min_use_grad = 5;       // minUseGrad: the least image gradient a pixel's depth is estimated at
    double camera_pixel_noise = 4; // sqrt(cameraPixelNoise2): image noise, grey levels
    double kf_usage_weight = 3;    // KFUsageWeight: keyframe selection by the share of points still seen
    double kf_dist_weight = 4;     // KFDistWeight: keyframe selection by the distance moved
    bool slam = true;              // doSlam: pose graph, loop closure (false: odometry only)
};

/// The image's crop for LSD-SLAM: the centred region whose sides are the largest multiples of 16.
struct Crop {
    int x0 = 0, y0 = 0, width = 0, height = 0;
};

Crop crop_to_multiple_of_16(int width, int height) {
    Crop c;
    c.width = width / 16 * 16;
    c.height = height / 16 * 16;
    c.x0 = (width - c.width) / 2;
    c.y0 = (height - c.height) / 2;
    return c;
}

cv::Mat to_grey(const stream::Image& image) {
    const cv::Mat m = stream::as_mat(image);
    cv::Mat grey;
    switch (image.format) {
    case stream::PixelFormat::Mono8:
        return m;
    case stream::PixelFormat::Mono16:
        m.convertTo(grey, CV_8U, 1.0 / 256);
        return grey;
    case stream::PixelFormat::Rgb8:
        cv::cvtColor(m, grey, cv::COLOR_RGB2GRAY);
        return grey;
    case stream::PixelFormat::Bgr8:
        cv::cvtColor(m, grey, cv::COLOR_BGR2GRAY);
        return grey;
    default:
        throw std::invalid_argument("not a camera image format");
    }
}

/// LSD-SLAM's Sim(3) camera-to-world as an isometry: its rotation and translation (the scale belongs to
/// the frame's depth map, not to where the camera is). Sim3: SophusUtil.h's global Sophus::Sim3d.
Eigen::Isometry3d to_isometry(const Sim3& camToWorld) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = camToWorld.rxso3().quaternion().normalized().toRotationMatrix().cast<double>();
    T.translation() = camToWorld.translation().cast<double>();
    return T;
}

class LsdSlamAdapter final : public algorithm::Algorithm {
  public:
    explicit LsdSlamAdapter(Config config) : config_(config) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        if (sensors.empty()) throw std::invalid_argument("lsd-slam needs a camera");
        const stream::SensorInfo& camera = sensors.begin()->second;
        camera_id_ = camera.id;
        if (!(camera.intrinsics[0] > 0 && camera.intrinsics[1] > 0 && camera.width >= 16 &&
              camera.height >= 16))
            throw std::invalid_argument("camera " + camera.name +
                                        " has no intrinsics or is smaller than 16 x 16");
        if (camera.camera_model != "pinhole" && !camera.camera_model.empty())
            throw std::invalid_argument("lsd-slam takes a pinhole camera; " + camera.name + " is " +
                                        camera.camera_model);
        width_ = static_cast<int>(camera.width), height_ = static_cast<int>(camera.height);
        K_ = cv::Matx33d(camera.intrinsics[0], 0, camera.intrinsics[2], 0, camera.intrinsics[1],
                         camera.intrinsics[3], 0, 0, 1);
        const bool distorted =
            std::any_of(camera.distortion.begin(), camera.distortion.end(), [](double d) { return d != 0; });
        if (distorted) {
            if (camera.distortion_model != "radtan" || camera.distortion.size() < 4 ||
                camera.distortion.size() > 5)
                throw std::invalid_argument(
                    "lsd-slam's adapter undistorts radtan (k1 k2 p1 p2 [k3]); camera " + camera.name +
                    " has " + camera.distortion_model);
            distortion_ = camera.distortion;
        }
        crop_ = crop_to_multiple_of_16(width_, height_);
        T_body_camera_ = stream::to_isometry(camera.T_body_sensor);

        // Upstream's globals (util/settings.cpp): no windows, no on-screen text, no files.
        lsd_slam::displayDepthMap = false;
        lsd_slam::onSceenInfoDisplay = false;
        lsd_slam::dumpMap = false;
        lsd_slam::plotTracking = false;
        lsd_slam::useFabMap = false;
        lsd_slam::doSlam = config_.slam;
        lsd_slam::minUseGrad = static_cast<float>(config_.min_use_grad);
        lsd_slam::cameraPixelNoise2 =
            static_cast<float>(config_.camera_pixel_noise * config_.camera_pixel_noise);
        lsd_slam::KFUsageWeight = static_cast<float>(config_.kf_usage_weight);
        lsd_slam::KFDistWeight = static_cast<float>(config_.kf_dist_weight);

        stdout = stderr; // upstream's printf (glibc: stdout is assignable); the protocol writes fd 1 itself
        std::cout.rdbuf(std::cerr.rdbuf());
        Eigen::Matrix3f K;
        K << static_cast<float>(K_(0, 0)), 0, static_cast<float>(K_(0, 2) - crop_.x0), 0,
            static_cast<float>(K_(1, 1)), static_cast<float>(K_(1, 2) - crop_.y0), 0, 0, 1;
        system_ = std::make_unique<lsd_slam::SlamSystem>(crop_.width, crop_.height, K, config_.slam);
    }

    algorithm::Output process(const stream::Record& record) override {
        if (record.header.sensor_id != camera_id_) return {};
        algorithm::Output out;
        const stream::Image image = stream::decode<stream::Image>(record);
        if (static_cast<int>(image.width) != width_ || static_cast<int>(image.height) != height_) {
            out.events.push_back({stream::EventKind::TrackingLost, "image is not the described size"});
            return out;
        }
        cv::Mat grey = to_grey(image);
        if (!distortion_.empty()) {
            cv::Mat undistorted;
            cv::undistort(grey, undistorted, K_, distortion_, K_);
            grey = undistorted;
        }
        // SlamSystem copies the image into its Frame: a contiguous crop is all it needs.
        const cv::Mat cropped = grey(cv::Rect(crop_.x0, crop_.y0, crop_.width, crop_.height)).clone();
        const double stamp_s = 1e-9 * static_cast<double>(record.header.stamp_ns);
        const int id = static_cast<int>(frames_.size());
        frames_.push_back({record.header.frame_id, record.header.stamp_ns});
        if (id == 0) {
            system_->randomInit(cropped.data, stamp_s, id);
            out.events.push_back({stream::EventKind::Initialised, "random depth map on the first image"});
        } else {
            system_->trackFrame(cropped.data, static_cast<unsigned>(id), true, stamp_s);
        }
        if (!tracked(id)) {
            if (!lost_)
                out.events.push_back(
                    {stream::EventKind::TrackingLost, "LSD-SLAM's tracker: lost, relocalising"});
            lost_ = true;
            return out;
        }
        if (lost_) out.events.push_back({stream::EventKind::Relocalised, "tracking a keyframe again"});
        lost_ = false;
        out.pose = body_pose(system_->getCurrentPoseEstimate().matrix().cast<double>());
        return out;
    }

    std::vector<algorithm::FinalPose> finish() override {
        if (!system_ || frames_.empty()) return {};
        system_->finalize();
        std::vector<algorithm::FinalPose> poses;
        for (lsd_slam::FramePoseStruct* p : system_->getAllPoses()) {
            if (p->frameID < 0 || p->frameID >= static_cast<int>(frames_.size())) continue;
            const Eigen::Isometry3d T_world_camera = to_isometry(p->getCamToWorld());
            poses.push_back({frames_[p->frameID].frame_id, frames_[p->frameID].stamp_ns,
                             stream::to_pose(stream::body_motion(T_body_camera_, T_world_camera))});
        }
        return poses;
    }

  private:
    struct FrameRef {
        std::uint64_t frame_id;
        std::int64_t stamp_ns;
    };

    /// Whether LSD-SLAM tracked frame `id`: tracking is good and its pose is the newest in the graph.
    bool tracked(int id) {
        if (!system_->trackingIsGood) return false;
        const auto poses = system_->getAllPoses();
        return !poses.empty() && poses.back()->frameID == id;
    }

    stream::Pose body_pose(const Eigen::Matrix4d& camToWorld) const {
        Eigen::Isometry3d T_world_camera(camToWorld);
        return stream::to_pose(stream::body_motion(T_body_camera_, T_world_camera));
    }

    Config config_;
    std::uint16_t camera_id_ = 0;
    int width_ = 0, height_ = 0;
    cv::Matx33d K_;
    std::vector<double> distortion_;
    Crop crop_;
    Eigen::Isometry3d T_body_camera_ = Eigen::Isometry3d::Identity();
    std::unique_ptr<lsd_slam::SlamSystem> system_; // its own aligned operator new (Eigen members)
    std::vector<FrameRef> frames_;                 // LSD-SLAM's frame id (the index) -> the stream's frame
    bool lost_ = false;
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<Config>(
    "lsd-slam", "LSD-SLAM itself (tum-vision/lsd_slam d1e6f0e, lsd_slam_core without ROS, in its own image)",
    {{stream::SensorKind::Camera, true,
      "one pinhole camera, radtan or no distortion (mono8, mono16, rgb8, bgr8)"}},
    algorithm::ParamTable<Config>()
        .number("min_use_grad", &Config::min_use_grad, algorithm::above(0),
                "minUseGrad: least image gradient for a depth estimate, grey levels")
        .number("camera_pixel_noise", &Config::camera_pixel_noise, algorithm::above(0),
                "image noise, grey levels (cameraPixelNoise2 is its square)")
        .number("kf_usage_weight", &Config::kf_usage_weight, algorithm::above(0),
                "KFUsageWeight: keyframe selection by the share of points still seen")
        .number("kf_dist_weight", &Config::kf_dist_weight, algorithm::above(0),
                "KFDistWeight: keyframe selection by the distance moved")
        .flag("slam", &Config::slam, "doSlam: pose graph and loop closure (false: odometry only)"),
    [](const Config& c) { return std::make_unique<LsdSlamAdapter>(c); }));

} // namespace

int main(int argc, char** argv) {
    return run::adapter_main("lsd-slam-adapter", argc, argv);
}
