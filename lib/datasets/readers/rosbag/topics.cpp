#include "datasets/readers/rosbag/topics.hpp"

#include "bag/bag.hpp"
#include "datasets/common/errors.hpp"

#include <sstream>
#include <vector>

namespace slamfuse::datasets {

namespace {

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

} // namespace

ChosenTopics choose_topics(const bag::Bag& b, const RosbagOptions& o, ConvertReport& report) {
    const RosbagTopics d = default_topics(o.dataset);
    const bool generic = o.dataset == "rosbag"; // the datasets take their candidates only
    ChosenTopics t;
    t.lidar = choose(b, o.topics.lidar, d.lidar, generic, "PointCloud2", "--lidar-topic", bag::is_cloud_type,
                     report);
    t.image =
        choose(b, o.topics.image, d.image, generic, "Image", "--image-topic", bag::is_image_type, report);
    t.imu = choose(b, o.topics.imu, d.imu, generic, "Imu", "--imu-topic", bag::is_imu_type, report);
    if (o.groundtruth.empty())
        t.pose = choose(b, o.topics.pose, d.pose, generic, "pose", "--pose-topic", bag::is_pose_type, report);
    if (t.lidar.empty() && t.image.empty()) {
        std::string list;
        for (const auto& topic : b.topics())
            if (bag::is_cloud_type(topic.type) || bag::is_image_type(topic.type))
                list += (list.empty() ? "" : ", ") + topic.name;
        throw DatasetError(o.path + ": no PointCloud2 or Image topic chosen (--lidar-topic, --image-topic; " +
                           (list.empty() ? std::string("the bag has none") : "the bag has " + list) + ")");
    }
    return t;
}

} // namespace slamfuse::datasets
