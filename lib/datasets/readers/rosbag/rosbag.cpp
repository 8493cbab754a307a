#include "datasets/readers/rosbag/rosbag.hpp"

#include "bag/bag.hpp"
#include "bag/stream.hpp"
#include "bag/trajectory.hpp"
#include "datasets/readers/rosbag/calibration.hpp"
#include "datasets/readers/extracted.hpp"
#include "datasets/common/frame_timing.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/stereo_frames.hpp"
#include "datasets/common/text.hpp"
#include "datasets/common/timed_files.hpp"
#include "datasets/common/timed_frames.hpp"
#include "geometry/se3.hpp"

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <sstream>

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

std::vector<std::string> split_candidates(const std::string& list) {
    std::vector<std::string> out;
    std::stringstream s(list);
    for (std::string item; std::getline(s, item, '|');)
        if (!item.empty()) out.push_back(item);
    return out;
}

/// A default candidate: a topic name, or "*/SUFFIX" for any namespace (/ROBOT/SUFFIX or /SUFFIX).
bool matches(const std::string& candidate, const std::string& topic) {
    if (candidate.rfind("*/", 0) != 0) return topic == candidate;
    const std::string suffix = candidate.substr(1);
    return topic.size() >= suffix.size() &&
           topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The topic of one kind: the flag's (checked), else the first default candidate present (topics in name
/// order for a "*/" candidate), else (`generic`, the `rosbag` reader)
/// the only topic of that kind other than /tf_static. Empty when none.
std::string choose(const bag::Bag& b, const std::string& given, const std::string& defaults, bool generic,
                   const char* kind, const char* flag, bool (*is_kind)(const std::string&),
                   ConvertReport& report) {
    const std::vector<bag::TopicInfo> topics = b.topics();
    if (!given.empty()) {
        const std::string name = given.substr(0, given.rfind('@'));
        const bag::TopicInfo t = b.topic(name);
        if (!is_kind(t.type))
            throw DatasetError(b.path() + ": topic " + name + " (" + flag + ") is " + t.type + ", not " +
                               kind);
        return given;
    }
    for (const std::string& c : split_candidates(defaults))
        for (const auto& t : topics)
            if (matches(c, t.name) && is_kind(t.type)) return t.name;
    std::vector<std::string> found;
    for (const auto& t : topics)
        if (is_kind(t.type) && t.name != "/tf_static")
            found.push_back(t.name); // calibration, not a trajectory
    if (!generic || found.empty()) return {};
    if (found.size() == 1) return found[0];
    std::string list;
    for (const auto& f : found)
        list += (list.empty() ? "" : ", ") + f;
    report.warnings.push_back(b.path() + ": several " + kind + " topics (" + list +
                              "), none used; choose with " + flag);
    return {};
}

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

} // namespace

RosbagTopics default_topics(const std::string& dataset) {
    if (dataset == "rosbag") return {};
    // Newer College (2020: Ouster OS1-64 driver `os1_cloud_node`, RealSense D435i; 2021 extension:
    // `os_cloud_node`, Alphasense cameras as JPEG CompressedImage). Sources: docs/datasets.md.
    if (dataset == "newer-college")
        return {"/os1_cloud_node/points|/os_cloud_node/points",
                "/camera/infra1/image_rect_raw|/alphasense_driver_ros/cam0/compressed|"
                "/alphasense_driver_ros/cam0",
                "/os1_cloud_node/imu|/os_cloud_node/imu|/alphasense_driver_ros/imu", "", ""};
    // DARPA SubT: the Army Research Laboratory's Tunnel/Urban Circuit reference bags name topics under the
    // robot's namespace (/ROBOT/lidar_points from the Ouster OS1-64, /ROBOT/imu/data from the Microstrain,
    // /ROBOT/multisense/left/image_rect_color/compressed), with no ground-truth pose topic (the platform's
    // /ROBOT/odom is odometry, not ground truth). Other teams' Velodyne bags: velodyne_points. Sources:
    // docs/datasets.md.
    if (dataset == "darpa-subt")
        return {"*/lidar_points|*/velodyne_points|*/os1_cloud_node/points|*/os_cloud_node/points",
                "*/multisense/left/image_rect_color/compressed|*/multisense/left/image_rect_color",
                "*/imu/data", "", ""};
    throw std::invalid_argument("unknown bag dataset '" + dataset + "'");
}

ConvertReport convert_rosbag(const RosbagOptions& o, ConvertContext& out) {
    if (is_dir(o.path)) return convert_extracted(o, out);
    ConvertReport report;
    require_file(o.path, "ROS 1 bag");
    if (o.sync_hz < 0) throw DatasetError("--sync-hz must be > 0");
    try {
        const bag::Bag b(o.path);
        const RosbagTopics d = default_topics(o.dataset);
        const bool generic = o.dataset == "rosbag"; // the datasets take their candidates only
        const std::string lidar_topic = choose(b, o.topics.lidar, d.lidar, generic, "PointCloud2",
                                               "--lidar-topic", bag::is_cloud_type, report);
        const std::string image_topic =
            choose(b, o.topics.image, d.image, generic, "Image", "--image-topic", bag::is_image_type, report);
        const std::string imu_topic =
            choose(b, o.topics.imu, d.imu, generic, "Imu", "--imu-topic", bag::is_imu_type, report);
        const std::string pose_topic =
            o.groundtruth.empty()
                ? choose(b, o.topics.pose, d.pose, generic, "pose", "--pose-topic", bag::is_pose_type, report)
                : std::string();
        if (lidar_topic.empty() && image_topic.empty()) {
            std::string list;
            for (const auto& t : b.topics())
                if (bag::is_cloud_type(t.type) || bag::is_image_type(t.type))
                    list += (list.empty() ? "" : ", ") + t.name;
            throw DatasetError(
                o.path + ": no PointCloud2 or Image topic chosen (--lidar-topic, --image-topic; " +
                (list.empty() ? std::string("the bag has none") : "the bag has " + list) + ")");
        }

        BagCalibrationOptions co;
        co.lidar_topic = lidar_topic;
        co.image_topic = image_topic;
        co.imu_topic = imu_topic;
        co.camera_info_topic = o.topics.camera_info;
        co.body_frame = o.body_frame;
        const BagCalibration calib = read_bag_calibration(b, co, report);

        std::vector<Timeline> data;
        if (!lidar_topic.empty()) data.push_back(timeline(b, lidar_topic));
        if (!image_topic.empty()) data.push_back(timeline(b, image_topic));

        std::vector<std::vector<std::int64_t>> stamps;
        for (const Timeline& t : data)
            stamps.push_back(t.stamps);
        const FramePlan plan = plan_frames(stamps, o.sync_hz, o.path, report);

        std::vector<stream::ImuSample> imu;
        if (!imu_topic.empty()) {
            const std::size_t n = b.topic(imu_topic).messages;
            for (std::size_t i = 0; i < n; ++i)
                imu.push_back(bag::to_stream(b.imu(imu_topic, i)));
            std::stable_sort(imu.begin(), imu.end(),
                             [](const auto& a, const auto& c) { return a.stamp_ns < c.stamp_ns; });
        } else {
            report.warnings.push_back(o.path + ": no IMU topic; no IMU");
        }
        geometry::Trajectory gt;
        std::string gt_frame;
        if (!o.groundtruth.empty()) {
            gt = read_ground_truth(o.groundtruth);
        } else if (!pose_topic.empty()) {
            bag::BagSpec spec{o.path, pose_topic.substr(0, pose_topic.rfind('@')), ""};
            if (pose_topic.find('@') != std::string::npos)
                spec.child = pose_topic.substr(pose_topic.rfind('@') + 1);
            std::string child;
            gt = bag::read_bag_trajectory(spec, &child);
            gt_frame = move_to_body(gt, child, calib, o.path + ": ground truth " + pose_topic, report);
        } else {
            report.warnings.push_back(o.path + ": no pose topic (and no --groundtruth); no ground truth");
        }

        stream::StreamInfo info;
        info.dataset = o.dataset;
        info.sequence = std::filesystem::path(o.path).stem().string();
        info.source = o.path;
        info.extra["body_frame"] = calib.body_frame.empty()
                                       ? std::string("none named (no frame_id, extrinsics identity)")
                                       : calib.body_frame;
        if (!lidar_topic.empty()) info.extra["lidar_topic"] = lidar_topic;
        if (!image_topic.empty()) info.extra["image_topic"] = image_topic;
        if (!imu_topic.empty()) info.extra["imu_topic"] = imu_topic;
        if (calib.camera) info.extra["camera_info_topic"] = calib.camera->topic;
        if (!gt.empty()) info.extra["groundtruth"] = o.groundtruth.empty() ? pose_topic : o.groundtruth;
        if (!gt_frame.empty()) info.extra["groundtruth_frame"] = gt_frame;
        if (o.sync_hz > 0) info.extra["sync_hz"] = std::to_string(o.sync_hz);
        begin_stream(out.writer, info, out.provenance);

        enum : std::uint16_t {
            kLidar = kTimedLidar,
            kCamera = kTimedCamera,
            kImu = kTimedImu,
            kGt = kTimedGt
        };
        const std::size_t image_at = lidar_topic.empty() ? 0 : 1; // position of the image topic in `data`
        if (!lidar_topic.empty()) {
            stream::SensorInfo s = lidar_sensor(
                lidar_topic, plan.rate_hz, bag::to_stream(b.cloud(lidar_topic, data[0].order[0]).points));
            s.T_body_sensor = calib.T_body_lidar;
            out.writer.write(s);
        }
        bag::ImageMessage first_image;
        if (!image_topic.empty()) {
            first_image = b.image(image_topic, data[image_at].order[0]);
            stream::SensorInfo s;
            s.id = kCamera;
            const stream::PixelFormat f = bag::to_stream(first_image.encoding);
            s.kind = f == stream::PixelFormat::Depth16 || f == stream::PixelFormat::Depth32F
                         ? stream::SensorKind::Depth
                         : stream::SensorKind::Camera;
            s.name = image_topic;
            s.rate_hz = o.sync_hz > 0 ? o.sync_hz : rate_of(data[image_at].stamps);
            s.width = first_image.width;
            s.height = first_image.height;
            s.format = f;
            s.camera_model = "pinhole";
            s.depth_scale = f == stream::PixelFormat::Depth16    ? 1000
                            : f == stream::PixelFormat::Depth32F ? 1
                                                                 : 0;
            s.T_body_sensor = calib.T_body_camera;
            if (const auto& c = calib.camera) {
                if (c->width != s.width || c->height != s.height)
                    throw DatasetError(o.path + ": topic " + c->topic + " is for " +
                                       std::to_string(c->width) + "x" + std::to_string(c->height) +
                                       " images, " + image_topic + " has " + std::to_string(s.width) + "x" +
                                       std::to_string(s.height));
                s.intrinsics = c->intrinsics;
                s.distortion_model = c->distortion_model;
                s.distortion = c->distortion;
            }
            out.writer.write(s);
        }
        if (!imu.empty()) {
            stream::SensorInfo s;
            s.id = kImu;
            s.kind = stream::SensorKind::Imu;
            s.name = imu_topic;
            s.T_body_sensor = calib.T_body_imu;
            s.rate_hz = rate_of(std::vector<std::int64_t>{imu.front().stamp_ns, imu.back().stamp_ns}) *
                        double(imu.size() - 1);
            out.writer.write(s);
        }
        if (!gt.empty())
            out.writer.write(ground_truth_sensor(kGt, o.sync_hz > 0 ? o.sync_hz : rate_of(gt.stamps_ns)));

        const auto write_data = [&](std::size_t i, std::uint64_t f, std::size_t n) {
            const std::size_t at = data[i].order[n];
            if (data[i].topic == lidar_topic) {
                const bag::CloudMessage c = b.cloud(lidar_topic, at);
                const std::vector<stream::Point> points = bag::to_stream(c.points);
                out.writer.write(stream::RecordMeta{kLidar, f, c.stamp_ns}, stream::PointCloud{points});
                return;
            }
            const bag::ImageMessage m = b.image(image_topic, at);
            if (m.width != first_image.width || m.height != first_image.height ||
                m.encoding != first_image.encoding)
                throw DatasetError(o.path + ": topic " + image_topic + ", message " + std::to_string(at) +
                                   ": image is " + std::to_string(m.width) + "x" + std::to_string(m.height) +
                                   ", unlike the first image of the topic");
            stream::Image img;
            img.width = m.width;
            img.height = m.height;
            img.format = bag::to_stream(m.encoding);
            img.stride = m.width * bag::bytes_per_pixel(m.encoding);
            img.depth_scale = img.format == stream::PixelFormat::Depth16 ? 1000 : 0;
            img.data = m.pixels.data();
            const bool depth =
                img.format == stream::PixelFormat::Depth16 || img.format == stream::PixelFormat::Depth32F;
            out.writer.write(depth ? stream::RecordType::Depth : stream::RecordType::Image,
                             stream::RecordMeta{kCamera, f, m.stamp_ns}, stream::encode(img));
        };
        write_timed_frames(out.writer, plan, {write_data, kImu, kGt, imu, gt, o.sync_hz > 0}, report);
    } catch (const bag::BagError& e) {
        throw DatasetError(e.what());
    } catch (const std::invalid_argument& e) {
        throw DatasetError(e.what());
    }
    return report;
}

} // namespace slamfuse::datasets
