#include "bag/decode.hpp"
#include "bag/reader.hpp"
#include "modules/modules.hpp"

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <algorithm>
#include <cstring>
#include <map>

namespace slamfuse::bag {

namespace {

std::int64_t to_ns(const ros::Time& t) {
    return std::int64_t(t.sec) * 1000000000 + std::int64_t(t.nsec);
}

std::vector<std::uint8_t> serialized(const rosbag::MessageInstance& m) {
    std::vector<std::uint8_t> buffer(m.size());
    ros::serialization::OStream out(buffer.data(), std::uint32_t(buffer.size()));
    m.write(out);
    return buffer;
}

/// The header stamp of a serialized message that starts with std_msgs/Header (seq, secs, nsecs, frame_id).
std::int64_t header_stamp(const rosbag::MessageInstance& m) {
    const std::vector<std::uint8_t> buffer = serialized(m);
    if (buffer.size() < 12) return to_ns(m.getTime());
    std::uint32_t secs = 0, nsecs = 0;
    std::memcpy(&secs, buffer.data() + 4, 4);
    std::memcpy(&nsecs, buffer.data() + 8, 4);
    return std::int64_t(secs) * 1000000000 + std::int64_t(nsecs);
}

} // namespace

/// Bag's queries through librosbag_storage (the module slamfuse-rosbag.so).
class RosBag final : public Reader {
  public:
    explicit RosBag(const std::string& path);
    std::vector<TopicInfo> topics() const override;
    TopicInfo topic(const std::string& name) const override;
    std::vector<std::int64_t> stamps(const std::string& topic) const override;
    std::vector<PoseSample> poses(const std::string& topic) const override;
    CloudMessage cloud(const std::string& topic, std::size_t i) const override;
    ImageMessage image(const std::string& topic, std::size_t i) const override;
    std::optional<CompressedImageMessage> compressed_image(const std::string& topic,
                                                           std::size_t i) const override;
    ImuMessage imu(const std::string& topic, std::size_t i) const override;
    CameraInfoMessage camera_info(const std::string& topic, std::size_t i) const override;
    std::string frame_id(const std::string& topic, std::size_t i) const override;

  private:
    std::string path_;
    rosbag::Bag bag_;
    std::map<std::string, TopicInfo> topics_;
    mutable std::map<std::string, std::vector<rosbag::MessageInstance>> messages_;

    const std::vector<rosbag::MessageInstance>& of(const std::string& topic) const {
        auto it = messages_.find(topic);
        if (it != messages_.end()) return it->second;
        std::vector<rosbag::MessageInstance> list;
        try {
            rosbag::View view(bag_, rosbag::TopicQuery(topic));
            for (const rosbag::MessageInstance& m : view)
                list.push_back(m);
        } catch (const std::exception& e) {
            throw BagError(path_ + ": topic " + topic + ": " + e.what());
        }
        return messages_.emplace(topic, std::move(list)).first->second;
    }

    const rosbag::MessageInstance& at(const std::string& topic, std::size_t i) const {
        const auto& list = of(topic);
        if (i >= list.size())
            throw BagError(path_ + ": topic " + topic + " has " + std::to_string(list.size()) +
                           " messages, no message " + std::to_string(i));
        return list[i];
    }

    template <class T> boost::shared_ptr<T> get(const std::string& topic, std::size_t i) const {
        const rosbag::MessageInstance& m = at(topic, i);
        boost::shared_ptr<T> msg;
        try {
            msg = m.instantiate<T>();
        } catch (const std::exception& e) {
            throw BagError(path_ + ": topic " + topic + ", message " + std::to_string(i) + ": " + e.what());
        }
        if (!msg)
            throw BagError(path_ + ": topic " + topic + " is " + m.getDataType() + ", not " +
                           ros::message_traits::DataType<T>::value());
        return msg;
    }
};

RosBag::RosBag(const std::string& bag_path) : path_(bag_path) {
    try {
        bag_.open(path_, rosbag::bagmode::Read);
        rosbag::View all(bag_);
        for (const rosbag::ConnectionInfo* c : all.getConnections()) {
            TopicInfo& t = topics_[c->topic];
            t.name = c->topic;
            t.type = c->datatype;
        }
        for (auto& [name, t] : topics_) {
            rosbag::View v(bag_, rosbag::TopicQuery(name));
            t.messages = v.size();
        }
    } catch (const std::exception& e) {
        throw BagError(bag_path + ": not a readable ROS 1 bag (" + e.what() + ")");
    }
}

std::vector<TopicInfo> RosBag::topics() const {
    std::vector<TopicInfo> list;
    for (const auto& [name, t] : topics_)
        list.push_back(t);
    return list;
}

TopicInfo RosBag::topic(const std::string& name) const {
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    std::string names;
    for (const auto& [n, t] : topics_)
        names += (names.empty() ? "" : ", ") + n;
    throw BagError(path_ + ": no topic " + name + " (topics: " + (names.empty() ? "none" : names) + ")");
}

std::vector<std::int64_t> RosBag::stamps(const std::string& name) const {
    const TopicInfo t = topic(name);
    std::vector<std::int64_t> list;
    for (const rosbag::MessageInstance& m : of(name))
        list.push_back(t.type == "tf2_msgs/TFMessage" ? to_ns(m.getTime()) : header_stamp(m));
    return list;
}

std::vector<PoseSample> RosBag::poses(const std::string& name) const {
    const TopicInfo t = topic(name);
    if (!is_pose_type(t.type))
        throw BagError(path_ + ": topic " + name + " is " + t.type +
                       ", not a pose type (PoseStamped, PoseWithCovarianceStamped, TransformStamped, "
                       "Odometry, Path, TFMessage)");
    std::vector<PoseSample> out;
    const std::size_t n = of(name).size();
    for (std::size_t i = 0; i < n; ++i) {
        if (t.type == "geometry_msgs/PoseStamped")
            out.push_back(decode_pose(*get<geometry_msgs::PoseStamped>(name, i)));
        else if (t.type == "geometry_msgs/PoseWithCovarianceStamped")
            out.push_back(decode_pose(*get<geometry_msgs::PoseWithCovarianceStamped>(name, i)));
        else if (t.type == "geometry_msgs/TransformStamped")
            out.push_back(decode_pose(*get<geometry_msgs::TransformStamped>(name, i)));
        else if (t.type == "nav_msgs/Odometry")
            out.push_back(decode_pose(*get<nav_msgs::Odometry>(name, i)));
        else if (t.type == "tf2_msgs/TFMessage") {
            const auto msg = get<tf2_msgs::TFMessage>(name, i);
            for (const auto& tr : msg->transforms)
                out.push_back(decode_pose(tr));
        } else if (t.type == "nav_msgs/Path" && i + 1 == n) { // the last path is the whole trajectory
            const auto msg = get<nav_msgs::Path>(name, i);
            for (const auto& p : msg->poses)
                out.push_back(decode_pose(p));
        }
    }
    return out;
}

CloudMessage RosBag::cloud(const std::string& name, std::size_t i) const {
    try {
        return decode_cloud(*get<sensor_msgs::PointCloud2>(name, i));
    } catch (const std::invalid_argument& e) {
        throw BagError(path_ + ": topic " + name + ", message " + std::to_string(i) + ": " + e.what());
    }
}

ImageMessage RosBag::image(const std::string& name, std::size_t i) const {
    const TopicInfo t = topic(name);
    try {
        if (t.type == "sensor_msgs/CompressedImage")
            return decode_image(*get<sensor_msgs::CompressedImage>(name, i));
        return decode_image(*get<sensor_msgs::Image>(name, i));
    } catch (const std::invalid_argument& e) {
        throw BagError(path_ + ": topic " + name + ", message " + std::to_string(i) + ": " + e.what());
    }
}

std::optional<CompressedImageMessage> RosBag::compressed_image(const std::string& name, std::size_t i) const {
    if (topic(name).type != "sensor_msgs/CompressedImage") return std::nullopt;
    const auto m = get<sensor_msgs::CompressedImage>(name, i);
    CompressedImageMessage out{to_ns(m->header.stamp), m->format, std::vector<std::byte>(m->data.size())};
    std::memcpy(out.data.data(), m->data.data(), m->data.size());
    return out;
}

ImuMessage RosBag::imu(const std::string& name, std::size_t i) const {
    return decode_imu(*get<sensor_msgs::Imu>(name, i));
}

CameraInfoMessage RosBag::camera_info(const std::string& name, std::size_t i) const {
    return decode_camera_info(*get<sensor_msgs::CameraInfo>(name, i));
}

std::string RosBag::frame_id(const std::string& name, std::size_t i) const {
    const TopicInfo t = topic(name);
    const std::string where = path_ + ": topic " + name + ", message " + std::to_string(i);
    if (t.type == "tf2_msgs/TFMessage") throw BagError(where + ": a TFMessage has no header");
    const std::vector<std::uint8_t> buffer = serialized(at(name, i));
    std::uint32_t length = 0;
    if (buffer.size() >= 16) std::memcpy(&length, buffer.data() + 12, 4);
    if (buffer.size() < 16 || buffer.size() - 16 < length) throw BagError(where + ": no header");
    return std::string(reinterpret_cast<const char*>(buffer.data() + 16), length);
}

namespace {
const ReaderModule kModule{
    [](const std::string& path) -> std::unique_ptr<Reader> { return std::make_unique<RosBag>(path); }};

} // namespace

} // namespace slamfuse::bag

SLAMFUSE_MODULE(slamfuse::bag::kModule)
