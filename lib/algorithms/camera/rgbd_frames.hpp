#pragma once
// The RGB-D front end shared by rgbd-odometry and kinfu: the camera and its registered depth sensor checked
// once at init, colour and depth records of the same frame paired, and the pair handed to a tracker as a
// grey image and a depth map in metres. The adapter to algorithm::Algorithm turns the tracker's answers into
// poses (T_world_body, world = body at the first tracked frame) and events, the same way for both.
// Include only inside these two algorithms: it pulls in OpenCV.
#include "algorithms/camera/undistortion.hpp"
#include "algorithm/algorithm.hpp"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace slamfuse::algorithms::camera {

/// A pinhole camera with its depth registered to it, as the sensor descriptions give it.
struct RgbdCamera {
    std::uint16_t camera_id = 0, depth_id = 0;
    int width = 0, height = 0;
    double fx = 0, fy = 0, cx = 0, cy = 0;
    cv::Mat K;              // 3x3 CV_64F
    Undistortion undistort; // float remap tables (CV_32FC1) when the camera has distortion
    Eigen::Isometry3d T_body_camera = Eigen::Isometry3d::Identity();
};

/// The one camera + registered depth of `sensors` (Camera and Depth kinds), checked: pinhole, positive
/// intrinsics inside the image, equal sizes, a usable depth format. Throws std::invalid_argument naming
/// what is wrong.
RgbdCamera describe_rgbd(const std::map<std::uint16_t, stream::SensorInfo>& sensors);

/// One colour + depth frame: grey CV_8U and depth CV_32F metres (0 = no measurement), undistorted.
struct RgbdFrame {
    std::uint64_t frame_id = 0;
    cv::Mat gray, depth;
};

/// The tracker's answer for one frame: the camera's pose in the first camera's frame, or why not.
struct Tracked {
    std::optional<Eigen::Isometry3d> T_world_camera;
    std::string lost_reason;    // when there is no pose
    bool keyframe = false;      // the frame became a keyframe (or was fused into the model)
    bool reinitialised = false; // tracking started afresh at this frame (after lost frames)
    std::string note;           // the keyframe event's message
};

class Tracker {
  public:
    virtual ~Tracker() = default;
    virtual Tracked track(const RgbdFrame& frame) = 0;
};
using TrackerFactory = std::function<std::unique_ptr<Tracker>(const RgbdCamera&)>;

/// Checks a frame before tracking: enough valid depth (fraction of pixels) and, when `need_texture`,
/// enough image gradient (fraction of pixels whose Sobel magnitude / 8 exceeds 10 grey levels). Returns
/// the reason it is unusable, or "".
std::string unusable_reason(const RgbdFrame& frame, double min_valid_depth, bool need_texture,
                            double min_texture);

/// The algorithm::Algorithm that pairs the records and drives the tracker made by `factory` at init.
std::unique_ptr<algorithm::Algorithm> make_rgbd_algorithm(TrackerFactory factory);

/// The sensors both algorithms declare.
std::vector<algorithm::SensorNeed> rgbd_sensor_needs();

} // namespace slamfuse::algorithms::camera
