#include "datasets/readers/rosbag/rosbag.hpp"
#include "errors/errors.hpp"

#include "bag/bag.hpp"
#include "bag/stream.hpp"
#include "bag/trajectory.hpp"
#include "datasets/common/files.hpp"
#include "datasets/common/frame_timing.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/sensors.hpp"
#include "datasets/common/timed_files.hpp"
#include "datasets/common/timed_frames.hpp"
#include "datasets/readers/extracted.hpp"
#include "datasets/readers/rosbag/calibration.hpp"
#include "datasets/readers/rosbag/topics.hpp"
#include "stream/image_header.hpp"

#include <algorithm>
#include <filesystem>
#include <numeric>

namespace slamfuse::datasets {

namespace {

/// One data topic's messages sorted by header stamp: `order[n]` is the bag index of the n-th.
struct Timeline {
    std::string topic;
    std::vector<std::int64_t> stamps;
    std::vector<std::size_t> order;
};

Timeline timeline(const bag::Bag& b, const std::string& topic) {
    Timeline t{topic, {}, {}};
    const std::vector<std::int64_t> raw = b.stamps(topic);
    t.order.resize(raw.size());
    std::iota(t.order.begin(), t.order.end(), 0);
    std::stable_sort(t.order.begin(), t.order.end(),
                     [&](std::size_t a, std::size_t c) { return raw[a] < raw[c]; });
    for (std::size_t i : t.order)
        t.stamps.push_back(raw[i]);
    if (t.stamps.empty()) throw DatasetError(b.path() + ": topic " + topic + " has no messages");
    return t;
}

/// What the bag holds: the chosen topics, calibration, the data topics' timelines (LiDAR first, then the
/// image), the frames, IMU samples, and the ground truth.
struct BagPlan {
    ChosenTopics topics;
    BagCalibration calib;
    std::vector<Timeline> data;
    std::size_t image_at = 0; // position of the image topic in `data`
    FramePlan frames;
    std::vector<stream::ImuSample> imu; // sorted
    geometry::Trajectory gt;
    std::string gt_frame; // the frame the poses are of (empty: not named by the topic)
};

/// Ground truth of frame `child` becomes the body's: T_world_body = T_world_child T_child_body, with
/// T_child_body from /tf_static. Unlinked frames stay as given, with a warning. Returns the frame the
/// poses are of now (empty: not named by the topic).
std::string move_to_body(geometry::Trajectory& gt, const std::string& child, const BagCalibration& calib,
                         const std::string& what, ConvertReport& report) {
    if (child.empty() || calib.body_frame.empty() || child == calib.body_frame) return child;
    const auto T_child_body = bag::lookup(calib.tree, child, calib.body_frame);
    if (!T_child_body) {
        report.warnings.push_back(what + " is the pose of frame " + child +
                                  ", not linked to the body frame " + calib.body_frame +
                                  " in /tf_static: left in " + child);
        return child;
    }
    for (geometry::Pose3& T : gt.poses)
        T = T * *T_child_body;
    return calib.body_frame;
}

std::vector<stream::ImuSample> read_imu_topic(const bag::Bag& b, const std::string& topic) {
    std::vector<stream::ImuSample> imu;
    const std::size_t n = b.topic(topic).messages;
    for (std::size_t i = 0; i < n; ++i)
        imu.push_back(bag::to_stream(b.imu(topic, i)));
    std::stable_sort(imu.begin(), imu.end(),
                     [](const auto& a, const auto& c) { return a.stamp_ns < c.stamp_ns; });
    return imu;
}

/// The --groundtruth file, else the pose topic's poses moved to the body frame.
void read_ground_truth_of(const RosbagOptions& o, BagPlan& p, ConvertReport& report) {
    const std::string& topic = p.topics.pose;
    if (!o.groundtruth.empty()) {
        p.gt = read_ground_truth(o.groundtruth);
    } else if (!topic.empty()) {
        bag::BagSpec spec{o.path, topic.substr(0, topic.rfind('@')), ""};
        if (topic.find('@') != std::string::npos) spec.child = topic.substr(topic.rfind('@') + 1);
        std::string child;
        p.gt = bag::read_bag_trajectory(spec, &child);
        p.gt_frame = move_to_body(p.gt, child, p.calib, o.path + ": ground truth " + topic, report);
    } else {
        report.warnings.push_back(o.path + ": no pose topic (and no --groundtruth); no ground truth");
    }
}

BagPlan plan(const bag::Bag& b, const RosbagOptions& o, ConvertReport& report) {
    BagPlan p;
    p.topics = choose_topics(b, o, report);
    BagCalibrationOptions co;
    co.lidar_topic = p.topics.lidar;
    co.image_topic = p.topics.image;
    co.imu_topic = p.topics.imu;
    co.camera_info_topic = o.topics.camera_info;
    co.body_frame = o.body_frame;
    p.calib = read_bag_calibration(b, co, report);

    if (!p.topics.lidar.empty()) p.data.push_back(timeline(b, p.topics.lidar));
    if (!p.topics.image.empty()) p.data.push_back(timeline(b, p.topics.image));
    p.image_at = p.topics.lidar.empty() ? 0 : 1;
    std::vector<std::vector<std::int64_t>> stamps;
    for (const Timeline& t : p.data)
        stamps.push_back(t.stamps);
    p.frames = plan_frames(stamps, o.sync_hz, o.path, report);

    if (!p.topics.imu.empty())
        p.imu = read_imu_topic(b, p.topics.imu);
    else
        report.warnings.push_back(o.path + ": no IMU topic; no IMU");
    read_ground_truth_of(o, p, report);
    return p;
}

stream::StreamInfo stream_info(const RosbagOptions& o, const BagPlan& p) {
    stream::StreamInfo info;
    info.dataset = o.dataset;
    info.sequence = std::filesystem::path(o.path).stem().string();
    info.source = o.path;
    info.extra["body_frame"] = p.calib.body_frame.empty()
                                   ? std::string("none named (no frame_id, extrinsics identity)")
                                   : p.calib.body_frame;
    if (!p.topics.lidar.empty()) info.extra["lidar_topic"] = p.topics.lidar;
    if (!p.topics.image.empty()) info.extra["image_topic"] = p.topics.image;
    if (!p.topics.imu.empty()) info.extra["imu_topic"] = p.topics.imu;
    if (p.calib.camera) info.extra["camera_info_topic"] = p.calib.camera->topic;
    if (!p.gt.empty()) info.extra["groundtruth"] = o.groundtruth.empty() ? p.topics.pose : o.groundtruth;
    if (!p.gt_frame.empty()) info.extra["groundtruth_frame"] = p.gt_frame;
    if (o.sync_hz > 0) info.extra["sync_hz"] = std::to_string(o.sync_hz);
    return info;
}

/// Depth images of a bag: 16-bit in mm (the ROS convention), 32-bit float in m.
double depth_scale_of(stream::PixelFormat f) {
    return f == stream::PixelFormat::Depth16 ? 1000 : f == stream::PixelFormat::Depth32F ? 1 : 0;
}

/// The camera (or depth camera) of the first image, with the CameraInfo intrinsics when there are any.
stream::SensorInfo camera_info(const RosbagOptions& o, const BagPlan& p, const bag::ImageMessage& first) {
    const stream::PixelFormat f = bag::to_stream(first.encoding);
    CameraDescription d{.id = kTimedCamera,
                        .name = p.topics.image,
                        .shape = {first.width, first.height, f},
                        .rate_hz = o.sync_hz > 0 ? o.sync_hz : rate_of(p.data[p.image_at].stamps),
                        .T_body_sensor = p.calib.T_body_camera,
                        .depth_scale = depth_scale_of(f)};
    if (const auto& c = p.calib.camera) {
        if (c->width != first.width || c->height != first.height)
            throw DatasetError(o.path + ": topic " + c->topic + " is for " + std::to_string(c->width) + "x" +
                               std::to_string(c->height) + " images, " + p.topics.image + " has " +
                               std::to_string(first.width) + "x" + std::to_string(first.height));
        d.intrinsics = c->intrinsics;
        d.distortion_model = c->distortion_model;
        d.distortion = c->distortion;
    }
    return camera_sensor(d);
}

/// The IMU; its rate from the span of its samples.
stream::SensorInfo imu_info(const BagPlan& p) {
    const double rate_hz = rate_of(std::vector<std::int64_t>{p.imu.front().stamp_ns, p.imu.back().stamp_ns}) *
                           double(p.imu.size() - 1);
    return imu_sensor(
        {.id = kTimedImu, .name = p.topics.imu, .rate_hz = rate_hz, .T_body_sensor = p.calib.T_body_imu});
}

/// The pixel layout a PNG/JPEG decodes to as bag::decode_image does it (OpenCV's IMREAD_UNCHANGED):
/// 8-bit gray Mono8, colour or palette Bgr8, 16-bit gray Mono16; nothing else is supported there.
std::optional<bag::Encoding> decoded_encoding(const stream::EncodedHeader& h) {
    if (h.channels == 1 && h.bit_depth <= 8) return bag::Encoding::Mono8;
    if (h.channels == 3 && h.bit_depth == 8) return bag::Encoding::Bgr8;
    if (h.channels == 1 && h.bit_depth == 16) return bag::Encoding::Mono16;
    return std::nullopt;
}

/// Image message `at` as a record of frame `f`; every image must have the first one's shape. With
/// keep_encoded a CompressedImage goes in as its file's bytes (an encoded record, not decoded).
void write_image_message(ConvertContext& out, const bag::Bag& b, const RosbagOptions& o,
                         const std::string& topic, const bag::ImageMessage& first, std::size_t at,
                         std::uint64_t f) {
    const std::string where = o.path + ": topic " + topic + ", message " + std::to_string(at);
    const auto unlike_first = [&](std::uint32_t width, std::uint32_t height) {
        return DatasetError(where + ": image is " + std::to_string(width) + "x" + std::to_string(height) +
                            ", unlike the first image of the topic");
    };
    const stream::PixelFormat format = bag::to_stream(first.encoding);
    const bool depth = format == stream::PixelFormat::Depth16 || format == stream::PixelFormat::Depth32F;
    const stream::RecordType type = depth ? stream::RecordType::Depth : stream::RecordType::Image;
    const double depth_scale = format == stream::PixelFormat::Depth16 ? 1000 : 0;
    if (out.keep_encoded)
        if (const auto c = b.compressed_image(topic, at);
            c && stream::sniff_encoding(c->data) != stream::ImageEncoding::Raw) {
            stream::EncodedHeader h;
            try {
                h = stream::read_encoded_header(c->data);
            } catch (const std::invalid_argument& e) {
                throw DatasetError(where + ": " + e.what());
            }
            if (decoded_encoding(h) != first.encoding) throw unlike_first(h.width, h.height);
            write_encoded_image(out, type, stream::RecordMeta{kTimedCamera, f, c->stamp_ns}, where, c->data,
                                {first.width, first.height, format}, depth_scale);
            return;
        }
    const bag::ImageMessage m = b.image(topic, at);
    if (m.width != first.width || m.height != first.height || m.encoding != first.encoding)
        throw unlike_first(m.width, m.height);
    stream::Image img;
    img.width = m.width;
    img.height = m.height;
    img.format = format;
    img.stride = m.width * bag::bytes_per_pixel(m.encoding);
    img.depth_scale = depth_scale;
    img.data = m.pixels.data();
    out.writer.write(type, stream::RecordMeta{kTimedCamera, f, m.stamp_ns}, stream::encode(img));
}

ConvertReport convert_bag(const RosbagOptions& o, ConvertContext& out) {
    ConvertReport report;
    const bag::Bag b(o.path);
    const BagPlan p = plan(b, o, report);
    begin_stream(out.writer, stream_info(o, p), out.provenance);

    const std::string& lidar = p.topics.lidar;
    if (!lidar.empty()) {
        const auto first_scan = bag::to_stream(b.cloud(lidar, p.data[0].order[0]).points);
        out.writer.write(lidar_sensor({.id = kTimedLidar,
                                       .name = lidar,
                                       .rate_hz = p.frames.rate_hz,
                                       .T_body_sensor = p.calib.T_body_lidar,
                                       .beams = beams_of(first_scan)}));
    }
    bag::ImageMessage first_image;
    if (!p.topics.image.empty()) {
        first_image = b.image(p.topics.image, p.data[p.image_at].order[0]);
        out.writer.write(camera_info(o, p, first_image));
    }
    if (!p.imu.empty()) out.writer.write(imu_info(p));
    if (!p.gt.empty())
        out.writer.write(ground_truth_sensor(
            {.id = kTimedGt, .rate_hz = o.sync_hz > 0 ? o.sync_hz : rate_of(p.gt.stamps_ns)}));

    const auto write_data = [&](std::size_t i, std::uint64_t f, std::size_t n) {
        const std::size_t at = p.data[i].order[n];
        if (p.data[i].topic != lidar)
            return write_image_message(out, b, o, p.topics.image, first_image, at, f);
        const bag::CloudMessage c = b.cloud(lidar, at);
        const std::vector<stream::Point> points = bag::to_stream(c.points);
        out.writer.write(stream::RecordMeta{kTimedLidar, f, c.stamp_ns}, stream::PointCloud{points});
    };
    write_timed_frames(out, p.frames, {write_data, p.imu, p.gt, o.sync_hz > 0}, report);
    return report;
}

} // namespace

void check_options(const RosbagOptions& o) {
    if (o.sync_hz < 0) throw UsageError("--sync-hz must be >= 0");
}

ConvertReport convert_rosbag(const RosbagOptions& o, ConvertContext& out) {
    check_options(o);
    if (is_dir(o.path)) return convert_extracted(o, out);
    require_file(o.path, "ROS 1 bag");
    try {
        return convert_bag(o, out);
    } catch (const bag::BagError& e) {
        throw DatasetError(e.what());
    } catch (const std::invalid_argument& e) {
        throw DatasetError(e.what());
    }
}

} // namespace slamfuse::datasets
