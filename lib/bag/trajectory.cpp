#include "bag/trajectory.hpp"

#include "bag/bag.hpp"
#include "bag/stream.hpp"
#include "bag/transforms.hpp"
#include "geometry/se3.hpp"

#include <algorithm>
#include <set>

namespace slamfuse::bag {

bool parse_bag_spec(const std::string& spec, BagSpec& out) {
    if (spec.rfind("bag:", 0) != 0) return false;
    const std::size_t colon = spec.rfind(':');
    if (colon <= 3) throw BagError(spec + ": expected bag:FILE:TOPIC");
    out.file = spec.substr(4, colon - 4);
    out.topic = spec.substr(colon + 1);
    out.child.clear();
    if (const std::size_t at = out.topic.rfind('@'); at != std::string::npos) {
        out.child = out.topic.substr(at + 1);
        out.topic = out.topic.substr(0, at);
        if (out.child.empty()) throw BagError(spec + ": expected bag:FILE:TOPIC@CHILD_FRAME");
    }
    if (out.file.empty() || out.topic.empty()) throw BagError(spec + ": expected bag:FILE:TOPIC");
    return true;
}

geometry::Trajectory read_bag_trajectory(const BagSpec& spec, std::string* child_frame) {
    const Bag bag(spec.file);
    const TopicInfo info = bag.topic(spec.topic);
    std::vector<PoseSample> poses = bag.poses(spec.topic);
    const std::string where = spec.file + ": topic " + spec.topic;
    if (info.type == "tf2_msgs/TFMessage" || !spec.child.empty()) {
        std::set<std::string> children;
        for (const PoseSample& p : poses)
            children.insert(p.child);
        std::string child = spec.child;
        if (child.empty() && children.size() == 1) child = *children.begin();
        if (!children.count(child)) {
            std::string list;
            for (const auto& c : children)
                list += (list.empty() ? "" : ", ") + c;
            throw BagError(where +
                           (child.empty() ? ": several child frames, choose one with @CHILD"
                                          : ": no child frame " + child) +
                           " (child frames: " + (list.empty() ? "none" : list) + ")");
        }
        std::erase_if(poses, [&](const PoseSample& p) { return p.child != child; });
        std::set<std::string> parents;
        for (const PoseSample& p : poses)
            parents.insert(p.frame);
        if (parents.size() > 1)
            throw BagError(where + ": child frame " + child + " has several parent frames");
    }
    std::stable_sort(poses.begin(), poses.end(),
                     [](const PoseSample& a, const PoseSample& b) { return a.stamp_ns < b.stamp_ns; });
    geometry::Trajectory t;
    t.source = "bag:" + spec.file + ":" + spec.topic + (spec.child.empty() ? "" : "@" + spec.child);
    for (const PoseSample& p : poses) {
        if (!t.stamps_ns.empty() && p.stamp_ns == t.stamps_ns.back()) continue;
        t.stamps_ns.push_back(p.stamp_ns);
        t.poses.push_back(geometry::from_stream(to_stream(p)));
    }
    if (t.empty()) throw BagError(where + " has no poses");
    if (child_frame) *child_frame = frame_name(poses.front().child);
    return t;
}

} // namespace slamfuse::bag
