#include "geometry/rosbag.hpp"

#include "geometry/trajectory_io.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <string_view>

namespace slamfuse::geometry {

namespace {

/// A bounds-checked little-endian cursor over bytes.
struct Cursor {
    std::string_view bytes;
    std::size_t at = 0;
    const std::string* name;

    [[noreturn]] void fail(const std::string& what) const {
        throw TrajectoryError(*name + ": byte " + std::to_string(at) + ": " + what);
    }
    std::string_view take(std::size_t n) {
        if (n > bytes.size() - at) fail("truncated bag record");
        const std::string_view v = bytes.substr(at, n);
        at += n;
        return v;
    }
    template <class T> T get() {
        T v;
        std::memcpy(&v, take(sizeof(T)).data(), sizeof(T));
        return v;
    }
    bool done() const { return at >= bytes.size(); }
};

/// A record header: fields name=value, each prefixed by its length.
std::map<std::string, std::string_view> header_fields(std::string_view h, Cursor& where) {
    std::map<std::string, std::string_view> f;
    Cursor c{h, 0, where.name};
    while (!c.done()) {
        const std::string_view field = c.take(c.get<std::uint32_t>());
        const std::size_t eq = field.find('=');
        if (eq == std::string_view::npos) where.fail("bad record header field");
        f.emplace(std::string(field.substr(0, eq)), field.substr(eq + 1));
    }
    return f;
}

struct Message {
    std::int64_t stamp_ns;
    Pose3 pose;
};

/// Header (seq, stamp, frame_id), then what precedes the pose in each supported type, then the pose.
Message decode(std::string_view data, const std::string& type, const std::string& name) {
    Cursor c{data, 0, &name};
    c.get<std::uint32_t>(); // seq
    const auto sec = c.get<std::uint32_t>(), nsec = c.get<std::uint32_t>();
    c.take(c.get<std::uint32_t>());                                  // frame_id
    if (type == "nav_msgs/Odometry") c.take(c.get<std::uint32_t>()); // child_frame_id
    double v[7];
    for (double& x : v)
        x = c.get<double>();
    const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    if (std::abs(q.norm() - 1.0) > 0.1) c.fail("quaternion norm " + std::to_string(q.norm()) + " is not 1");
    return {std::int64_t(sec) * 1'000'000'000 + nsec, make_pose({v[0], v[1], v[2]}, q)};
}

} // namespace

bool parse_bag_spec(const std::string& spec, std::string& file, std::string& topic) {
    if (spec.rfind("bag:", 0) != 0) return false;
    const std::size_t colon = spec.rfind(':');
    if (colon <= 3) throw TrajectoryError(spec + ": expected bag:FILE:TOPIC");
    file = spec.substr(4, colon - 4);
    topic = spec.substr(colon + 1);
    if (file.empty() || topic.empty()) throw TrajectoryError(spec + ": expected bag:FILE:TOPIC");
    return true;
}

Trajectory read_bag_trajectory(const std::string& path, const std::string& topic) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw TrajectoryError(path + ": cannot open");
    std::ostringstream s;
    s << in.rdbuf();
    const std::string bytes = s.str();
    const std::string_view magic = "#ROSBAG V2.0\n";
    if (bytes.compare(0, magic.size(), magic) != 0)
        throw TrajectoryError(path + ": not a ROS 1 bag (version 2.0)");

    std::map<std::uint32_t, std::string> types; // connection id -> message type, for the topic
    std::vector<std::string> topics;
    std::vector<Message> messages;
    const auto walk = [&](auto&& self, std::string_view region, std::size_t base) -> void {
        Cursor c{region, 0, &path};
        while (!c.done()) {
            const std::size_t start = c.at;
            Cursor where{region, start, &path};
            const auto fields = header_fields(c.take(c.get<std::uint32_t>()), where);
            const std::string_view data = c.take(c.get<std::uint32_t>());
            const auto op_it = fields.find("op");
            if (op_it == fields.end() || op_it->second.size() != 1) where.fail("record without op");
            const auto op = static_cast<unsigned char>(op_it->second[0]);
            const auto u32 = [&](const char* key) {
                const auto it = fields.find(key);
                if (it == fields.end() || it->second.size() != 4)
                    where.fail(std::string("record without ") + key);
                std::uint32_t v;
                std::memcpy(&v, it->second.data(), 4);
                return v;
            };
            if (op == 0x05) { // chunk
                const auto comp = fields.find("compression");
                const std::string compression = comp == fields.end() ? "none" : std::string(comp->second);
                if (compression != "none")
                    throw TrajectoryError(path + ": compressed chunks (" + compression +
                                          ") are not supported");
                self(self, data, base + start);
            } else if (op == 0x07) { // connection
                const auto t = fields.find("topic");
                if (t == fields.end()) where.fail("connection without topic");
                if (std::find(topics.begin(), topics.end(), t->second) == topics.end())
                    topics.emplace_back(t->second);
                if (t->second != topic) continue;
                Cursor dc{data, 0, &path};
                const auto conn = header_fields(data, dc);
                const auto type = conn.find("type");
                if (type == conn.end()) where.fail("connection without type");
                types[u32("conn")] = std::string(type->second);
            } else if (op == 0x02) { // message data
                const auto it = types.find(u32("conn"));
                if (it == types.end()) continue;
                if (it->second != "geometry_msgs/PoseStamped" &&
                    it->second != "geometry_msgs/PoseWithCovarianceStamped" &&
                    it->second != "nav_msgs/Odometry")
                    throw TrajectoryError(
                        path + ": topic " + topic + " has type " + it->second +
                        " (supported: geometry_msgs/PoseStamped, PoseWithCovarianceStamped, "
                        "nav_msgs/Odometry)");
                messages.push_back(decode(data, it->second, path));
            }
        }
    };
    walk(walk, std::string_view(bytes).substr(magic.size()), magic.size());
    if (types.empty()) {
        std::string list;
        for (const auto& t : topics)
            list += (list.empty() ? "" : ", ") + t;
        throw TrajectoryError(path + ": no topic " + topic + " (topics: " + list + ")");
    }
    std::stable_sort(messages.begin(), messages.end(),
                     [](const Message& a, const Message& b) { return a.stamp_ns < b.stamp_ns; });
    Trajectory t;
    t.source = "bag:" + path + ":" + topic;
    for (const Message& m : messages) {
        if (!t.stamps_ns.empty() && m.stamp_ns == t.stamps_ns.back()) continue;
        t.stamps_ns.push_back(m.stamp_ns);
        t.poses.push_back(m.pose);
    }
    if (t.empty()) throw TrajectoryError(path + ": topic " + topic + " has no messages");
    return t;
}

} // namespace slamfuse::geometry
