#include "datasets/readers/rosbag/calibration.hpp"

#include "bag/bag.hpp"
#include "bag/transforms.hpp"
#include "datasets/common/text.hpp"

#include <algorithm>

namespace slamfuse::datasets {

namespace {

bool has_topic(const bag::Bag& b, const std::string& name) {
    const auto topics = b.topics();
    return std::any_of(topics.begin(), topics.end(), [&](const auto& t) { return t.name == name; });
}

/// Intrinsics of the images of `image_topic`: K and D, or for rectified images (a topic name with
/// "image_rect") P's fx, fy, cx, cy and no distortion.
/// `flag`: the topic was given with --camera-info-topic (named in the error).
CameraCalibration camera_of(const bag::Bag& b, const std::string& topic, const std::string& image_topic,
                            bool flag) {
    const bag::TopicInfo t = b.topic(topic);
    if (!bag::is_camera_info_type(t.type))
        throw DatasetError(b.path() + ": topic " + topic + (flag ? " (--camera-info-topic)" : "") + " is " +
                           t.type + ", not sensor_msgs/CameraInfo");
    if (t.messages == 0) throw DatasetError(b.path() + ": topic " + topic + " has no messages");
    const bag::CameraInfoMessage m = b.camera_info(topic, 0);
    CameraCalibration c;
    c.topic = topic;
    c.width = m.width;
    c.height = m.height;
    const bool rectified = image_topic.find("image_rect") != std::string::npos;
    c.intrinsics = rectified ? std::array<double, 4>{m.P[0], m.P[5], m.P[2], m.P[6]}
                             : std::array<double, 4>{m.K[0], m.K[4], m.K[2], m.K[5]};
    if (c.intrinsics[0] <= 0 || c.intrinsics[1] <= 0)
        throw DatasetError(b.path() + ": topic " + topic + ": " + (rectified ? "P" : "K") +
                           " has no focal length (fx " + std::to_string(c.intrinsics[0]) + ", fy " +
                           std::to_string(c.intrinsics[1]) + ")");
    const bool zero = rectified || std::all_of(m.D.begin(), m.D.end(), [](double d) { return d == 0; });
    c.distortion_model = zero ? "none" : m.distortion_model == "plumb_bob" ? "radtan" : m.distortion_model;
    if (!zero) c.distortion = m.D;
    return c;
}

} // namespace

std::string camera_info_topic_for(const std::string& image_topic) {
    std::string t = image_topic;
    const std::string suffix = "/compressed";
    if (t.size() > suffix.size() && t.compare(t.size() - suffix.size(), suffix.size(), suffix) == 0)
        t.resize(t.size() - suffix.size());
    const std::size_t slash = t.rfind('/');
    return (slash == std::string::npos ? std::string() : t.substr(0, slash)) + "/camera_info";
}

BagCalibration read_bag_calibration(const bag::Bag& b, const BagCalibrationOptions& o,
                                    ConvertReport& report) {
    BagCalibration out;
    if (!o.image_topic.empty()) {
        const std::string topic =
            o.camera_info_topic.empty() ? camera_info_topic_for(o.image_topic) : o.camera_info_topic;
        if (!o.camera_info_topic.empty() || has_topic(b, topic))
            out.camera = camera_of(b, topic, o.image_topic, !o.camera_info_topic.empty());
        else
            report.warnings.push_back(
                b.path() + ": no " + topic +
                " (CameraInfo); camera intrinsics unknown (0); give --camera-info-topic");
    }

    // Each sensor's frame: the frame_id of its first message.
    struct Sensor {
        const std::string& topic;
        stream::Pose& T;
        std::string frame;
    };
    std::vector<Sensor> sensors;
    const std::vector<std::pair<const std::string*, stream::Pose*>> data = {
        {&o.lidar_topic, &out.T_body_lidar},
        {&o.image_topic, &out.T_body_camera},
        {&o.imu_topic, &out.T_body_imu}};
    for (const auto& [topic, T] : data)
        if (!topic->empty()) sensors.push_back({*topic, *T, b.frame_id(*topic, 0)});

    const bool has_tf = has_topic(b, o.tf_topic);
    if (has_tf) out.tree = bag::make_tree(b.poses(o.tf_topic));
    const bag::TransformTree& tree = out.tree;
    const auto known = [&](const std::string& f) {
        return bag::has_frame(tree, f) || std::any_of(sensors.begin(), sensors.end(), [&](const Sensor& s) {
                   return bag::frame_name(s.frame) == bag::frame_name(f);
               });
    };
    if (!o.body_frame.empty()) {
        if (!known(o.body_frame))
            throw DatasetError(b.path() + ": --body-frame " + o.body_frame + " is in neither " + o.tf_topic +
                               " nor a sensor's frame_id");
        out.body_frame = bag::frame_name(o.body_frame);
    } else if (bag::has_frame(tree, "base_link")) {
        out.body_frame = "base_link";
    } else { // the first frame_id of: the IMU (last in `sensors`), the LiDAR, the camera
        std::vector<const Sensor*> order;
        if (!o.imu_topic.empty()) order.push_back(&sensors.back());
        for (const Sensor& s : sensors)
            order.push_back(&s);
        for (const Sensor* s : order)
            if (out.body_frame.empty()) out.body_frame = bag::frame_name(s->frame);
    }
    if (!has_tf)
        report.warnings.push_back(b.path() + ": no " + o.tf_topic + "; sensor extrinsics identity" +
                                  (out.body_frame.empty() ? std::string(" (no frame_id either)")
                                                          : " (body frame " + out.body_frame + ")"));
    for (Sensor& s : sensors) {
        if (s.frame.empty() && has_tf)
            report.warnings.push_back(b.path() + ": " + s.topic +
                                      " has no frame_id; its extrinsics are identity");
        else if (const auto T = bag::lookup(tree, out.body_frame, s.frame))
            s.T = geometry::to_stream(*T);
        else if (has_tf)
            report.warnings.push_back(b.path() + ": frame " + s.frame + " of " + s.topic +
                                      " is not linked to " + out.body_frame + " in " + o.tf_topic +
                                      "; its extrinsics are identity");
    }
    return out;
}

} // namespace slamfuse::datasets
