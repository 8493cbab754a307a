#include "algorithms/camera/rgbd_frames.hpp"

#include "geometry/se3.hpp"
#include "stream/opencv.hpp"
#include "stream/reader.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace slamfuse::algorithms::camera {
namespace {

std::string size_text(std::uint32_t w, std::uint32_t h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

class RgbdAlgorithm final : public algorithm::Algorithm {
  public:
    explicit RgbdAlgorithm(TrackerFactory factory) : factory_(std::move(factory)) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        camera_ = describe_rgbd(sensors);
        depth_scale_ = sensors.at(camera_.depth_id).depth_scale;
        tracker_ = factory_(camera_);
    }

    algorithm::Output process(const stream::Record& record) override {
        algorithm::Output out;
        const std::uint16_t sensor = record.header.sensor_id;
        if (sensor != camera_.camera_id && sensor != camera_.depth_id) return out; // another camera
        const std::uint64_t frame = record.header.frame_id;
        // A pending half of an older frame never got its partner: that frame is lost.
        if (pending_ && pending_frame_ != frame) {
            out.events.push_back(
                {stream::EventKind::TrackingLost, "frame " + std::to_string(pending_frame_) + " has no " +
                                                      (pending_is_depth_ ? "colour image" : "depth image")});
            lost_ = true;
            pending_ = false;
        }
        const bool is_depth = sensor == camera_.depth_id;
        cv::Mat& slot = is_depth ? current_.depth : current_.gray;
        std::string bad;
        try {
            slot = is_depth ? read_depth(record) : read_gray(record);
        } catch (const std::invalid_argument& e) {
            bad = e.what();
            slot.release();
        }
        if (!pending_) {
            pending_ = true;
            pending_frame_ = frame;
            pending_is_depth_ = is_depth;
            pending_bad_ = bad;
            return out;
        }
        if (pending_is_depth_ == is_depth) { // the same sensor twice in one frame: keep the newer
            pending_bad_ = bad;
            return out;
        }
        pending_ = false;
        if (bad.empty()) bad = pending_bad_;
        Tracked tracked;
        if (!bad.empty()) {
            tracked.lost_reason = bad;
        } else {
            current_.frame_id = frame;
            tracked = tracker_->track(current_);
        }
        answer(tracked, out);
        return out;
    }

  private:
    void answer(const Tracked& tracked, algorithm::Output& out) {
        if (!tracked.T_world_camera) {
            out.events.push_back({stream::EventKind::TrackingLost, tracked.lost_reason});
            lost_ = true;
            return;
        }
        if (!started_ || tracked.reinitialised)
            out.events.push_back({stream::EventKind::Initialised, started_
                                                                      ? "started afresh after lost frames"
                                                                      : "started at the first usable frame"});
        else if (lost_)
            out.events.push_back({stream::EventKind::Relocalised, "tracking again"});
        if (tracked.keyframe) out.events.push_back({stream::EventKind::Keyframe, tracked.note});
        started_ = true;
        lost_ = false;
        // T_world_body with world = body at the first frame: T_bc T_c0_ck T_bc^-1.
        const Eigen::Isometry3d& T_bc = camera_.T_body_camera;
        out.pose = geometry::to_stream(T_bc * *tracked.T_world_camera * T_bc.inverse());
    }

    cv::Mat check_size(const stream::Image& image, const char* what) const {
        if (static_cast<int>(image.width) != camera_.width ||
            static_cast<int>(image.height) != camera_.height)
            throw std::invalid_argument(std::string(what) + " is " + size_text(image.width, image.height) +
                                        ", the camera is described as " +
                                        size_text(camera_.width, camera_.height));
        return stream::as_mat(image);
    }

    cv::Mat read_gray(const stream::Record& record) const {
        const stream::Image image = stream::decode<stream::Image>(record);
        const cv::Mat in = check_size(image, "the colour image");
        cv::Mat gray;
        switch (image.format) {
        case stream::PixelFormat::Rgb8:
            cv::cvtColor(in, gray, cv::COLOR_RGB2GRAY);
            break;
        case stream::PixelFormat::Bgr8:
            cv::cvtColor(in, gray, cv::COLOR_BGR2GRAY);
            break;
        case stream::PixelFormat::Mono8:
            gray = in.clone();
            break;
        case stream::PixelFormat::Mono16:
            in.convertTo(gray, CV_8U, 1.0 / 256);
            break;
        default:
            throw std::invalid_argument("the colour image is " + stream::to_string(image.format) +
                                        ", not an 8/16-bit mono or RGB/BGR image");
        }
        return camera_.undistort.apply(gray, cv::INTER_LINEAR);
    }

    cv::Mat read_depth(const stream::Record& record) const {
        const stream::Image image = stream::decode<stream::Image>(record);
        const cv::Mat in = check_size(image, "the depth image");
        cv::Mat depth;
        if (image.format == stream::PixelFormat::Depth16 || image.format == stream::PixelFormat::Mono16) {
            const double scale = image.depth_scale > 0 ? image.depth_scale : depth_scale_;
            if (!(scale > 0)) throw std::invalid_argument("the 16-bit depth image has no depth scale");
            in.convertTo(depth, CV_32F, 1.0 / scale);
        } else if (image.format == stream::PixelFormat::Depth32F) {
            depth = in.clone();
            // NaN, infinite or negative depth: no measurement.
            cv::Mat bad = (depth != depth) | (depth < 0) | (depth > 1e6);
            depth.setTo(0, bad);
        } else {
            throw std::invalid_argument("the depth image is " + stream::to_string(image.format) +
                                        ", not depth16 or depth32f");
        }
        return camera_.undistort.apply(depth, cv::INTER_NEAREST);
    }

    TrackerFactory factory_;
    RgbdCamera camera_;
    double depth_scale_ = 0;
    std::unique_ptr<Tracker> tracker_;
    RgbdFrame current_;
    bool pending_ = false, pending_is_depth_ = false;
    std::uint64_t pending_frame_ = 0;
    std::string pending_bad_;
    bool started_ = false, lost_ = false;
};

} // namespace

RgbdCamera describe_rgbd(const std::map<std::uint16_t, stream::SensorInfo>& sensors) {
    const stream::SensorInfo* depth = nullptr;
    for (const auto& [id, s] : sensors)
        if (s.kind == stream::SensorKind::Depth) {
            if (depth) throw std::invalid_argument("the stream describes several depth sensors; give one");
            depth = &s;
        }
    if (!depth) throw std::invalid_argument("the stream describes no depth sensor");
    if (depth->members.size() != 1)
        throw std::invalid_argument("depth sensor '" + depth->name +
                                    "' does not name the one camera it is registered to (members)");
    const auto it = sensors.find(depth->members[0]);
    if (it == sensors.end() || it->second.kind != stream::SensorKind::Camera)
        throw std::invalid_argument("depth sensor '" + depth->name + "' is registered to sensor " +
                                    std::to_string(depth->members[0]) + ", which is not a described camera");
    const stream::SensorInfo& cam = it->second;
    if (cam.camera_model != "pinhole")
        throw std::invalid_argument("camera '" + cam.name + "' has model '" + cam.camera_model +
                                    "'; rgbd-odometry and kinfu need a pinhole camera");
    if (cam.width < 16 || cam.height < 16)
        throw std::invalid_argument("camera '" + cam.name + "' is " + size_text(cam.width, cam.height) +
                                    "; need at least 16x16");
    if (depth->width != cam.width || depth->height != cam.height)
        throw std::invalid_argument("depth '" + depth->name + "' is " +
                                    size_text(depth->width, depth->height) + " but camera '" + cam.name +
                                    "' is " + size_text(cam.width, cam.height) +
                                    "; registered depth has the camera's size");
    const auto [fx, fy, cx, cy] = cam.intrinsics;
    if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy) || !(cx > 0) || !(cy > 0) ||
        !(cx < cam.width) || !(cy < cam.height))
        throw std::invalid_argument("camera '" + cam.name +
                                    "': intrinsics fx fy cx cy must be positive with the principal point "
                                    "inside the image");
    if (depth->format == stream::PixelFormat::Depth16 && !(depth->depth_scale > 0))
        throw std::invalid_argument("depth '" + depth->name + "' is depth16 without a positive depth_scale");
    RgbdCamera c;
    c.camera_id = cam.id;
    c.depth_id = depth->id;
    c.width = static_cast<int>(cam.width);
    c.height = static_cast<int>(cam.height);
    c.fx = fx, c.fy = fy, c.cx = cx, c.cy = cy;
    c.K = camera_matrix(cam);
    c.undistort = make_undistortion(cam, CV_32FC1);
    c.T_body_camera = geometry::from_stream(cam.T_body_sensor);
    return c;
}

std::string unusable_reason(const RgbdFrame& frame, double min_valid_depth, bool need_texture,
                            double min_texture) {
    const double n = static_cast<double>(frame.depth.total());
    const double valid = cv::countNonZero(frame.depth > 0) / n;
    if (valid < min_valid_depth)
        return "only " + std::to_string(static_cast<int>(100 * valid)) + "% of the pixels have depth";
    if (!need_texture) return "";
    // Texture on the half-size image: |Sobel| / 8 is the grey-level change per pixel.
    cv::Mat half, gx, gy, magnitude;
    cv::pyrDown(frame.gray, half);
    cv::Sobel(half, gx, CV_32F, 1, 0, 3, 1.0 / 8);
    cv::Sobel(half, gy, CV_32F, 0, 1, 3, 1.0 / 8);
    cv::magnitude(gx, gy, magnitude);
    const double textured = cv::countNonZero(magnitude > 10) / static_cast<double>(half.total());
    if (textured < min_texture)
        return "too little texture: " + std::to_string(static_cast<int>(1000 * textured) / 10.0) +
               "% of the pixels have an image gradient";
    return "";
}

std::unique_ptr<algorithm::Algorithm> make_rgbd_algorithm(TrackerFactory factory) {
    return std::make_unique<RgbdAlgorithm>(std::move(factory));
}

std::vector<algorithm::SensorNeed> rgbd_sensor_needs() {
    return {{stream::SensorKind::Camera, true,
             "the pinhole camera (RGB, BGR or mono) the depth is registered to"},
            {stream::SensorKind::Depth, true,
             "depth registered to that camera (depth16 with a scale, or depth32f)"}};
}

} // namespace slamfuse::algorithms::camera
