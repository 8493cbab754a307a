#include "stream/summary.hpp"

#include "stream/error.hpp"
#include "stream/reader.hpp"

#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_set>

namespace slamfuse::stream {

StreamSummary summarize(Reader& reader) {
    StreamSummary s;
    std::unordered_set<std::uint64_t> frames;
    try {
        while (const Record* r = reader.next()) {
            const auto& h = r->header;
            auto& c = s.counts[{h.type, h.sensor_id}];
            ++c.records;
            c.payload_bytes += h.payload_size;
            if (r->type() == RecordType::Provenance) s.provenance.push_back(decode<Provenance>(*r));
            if (h.frame_id != kNoFrame) frames.insert(h.frame_id);
            if (is_sensor_data(h.type)) {
                if (!s.has_stamps || h.stamp_ns < s.first_stamp_ns) s.first_stamp_ns = h.stamp_ns;
                if (!s.has_stamps || h.stamp_ns > s.last_stamp_ns) s.last_stamp_ns = h.stamp_ns;
                s.has_stamps = true;
            }
        }
    } catch (const StreamError& e) {
        s.error = e.what();
    }
    s.info = reader.info();
    s.sensors = reader.sensors();
    s.records = reader.records_read() - (reader.complete() ? 1 : 0);
    s.frames = frames.size();
    s.mapped = reader.mapped();
    s.version_minor = reader.version_minor();
    s.complete = reader.complete();
    s.good_bytes = reader.good_bytes();
    return s;
}

namespace {

std::string sensor_line(const SensorInfo& s) {
    std::ostringstream o;
    o << "  [" << s.id << "] " << s.name << " (" << to_string(s.kind) << ")";
    if (s.rate_hz > 0) o << " " << s.rate_hz << " Hz";
    if (s.width > 0) o << " " << s.width << "x" << s.height << " " << to_string(s.format);
    if (s.intrinsics[0] > 0)
        o << " fx=" << s.intrinsics[0] << " fy=" << s.intrinsics[1] << " cx=" << s.intrinsics[2]
          << " cy=" << s.intrinsics[3];
    if (!s.distortion_model.empty()) o << " " << s.distortion_model;
    if (s.depth_scale > 0) o << " depth_scale=" << s.depth_scale;
    if (s.beams > 0) o << " beams=" << s.beams << " fov=[" << s.fov_down_deg << "," << s.fov_up_deg << "]";
    if (s.max_range > 0) o << " range=[" << s.min_range << "," << s.max_range << "]";
    if (!s.reference.empty()) o << " of " << s.reference;
    if (!s.algorithm.empty()) o << " by " << s.algorithm;
    return o.str();
}

// Integer nanoseconds as exact decimal seconds (a double cannot hold 1e18 ns to the nanosecond).
std::string seconds(std::int64_t ns) {
    char buf[48];
    const char* sign = ns < 0 ? "-" : "";
    const std::uint64_t a = ns < 0 ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
    std::snprintf(buf, sizeof buf, "%s%llu.%09llu", sign, static_cast<unsigned long long>(a / 1'000'000'000),
                  static_cast<unsigned long long>(a % 1'000'000'000));
    return buf;
}

std::string sensor_name(const StreamSummary& s, std::uint16_t id) {
    if (id == kNoSensor) return "-";
    auto it = s.sensors.find(id);
    return it == s.sensors.end() ? std::to_string(id) : it->second.name;
}

} // namespace

std::string to_text(const StreamSummary& s) {
    std::ostringstream o;
    o << "stream    slamfuse " << kVersionMajor << "." << s.version_minor << ", " << s.good_bytes << " bytes"
      << (s.mapped ? " (memory-mapped)" : "") << "\n";
    o << "dataset   " << (s.info.dataset.empty() ? "-" : s.info.dataset);
    if (!s.info.sequence.empty()) o << " / " << s.info.sequence;
    o << "\n";
    if (!s.info.source.empty()) o << "source    " << s.info.source << "\n";
    for (const auto& [k, v] : s.info.extra)
        o << "info      " << k << " = " << v << "\n";
    for (const auto& p : s.provenance) {
        o << "stage     " << p.tool << " " << p.version;
        for (const auto& a : p.args)
            o << " " << a;
        o << "\n";
    }
    o << "sensors   " << s.sensors.size() << "\n";
    for (const auto& [id, sensor] : s.sensors)
        o << sensor_line(sensor) << "\n";
    o << "records   " << s.records << " in " << s.frames << " frames\n";
    for (const auto& [key, c] : s.counts) {
        char line[160];
        std::snprintf(line, sizeof line, "  %-20s %-16s %10llu records %14llu bytes\n",
                      type_name(key.first).c_str(), sensor_name(s, key.second).c_str(),
                      static_cast<unsigned long long>(c.records),
                      static_cast<unsigned long long>(c.payload_bytes));
        o << line;
    }
    if (s.has_stamps) {
        o << "time      " << seconds(s.first_stamp_ns) << " .. " << seconds(s.last_stamp_ns) << " s ("
          << seconds(s.last_stamp_ns - s.first_stamp_ns) << " s)\n";
    }
    if (s.complete)
        o << "status    complete\n";
    else
        o << "status    TRUNCATED: last good record ends at byte " << s.good_bytes << ": " << s.error << "\n";
    return o.str();
}

std::string to_json(const StreamSummary& s) {
    using nlohmann::json;
    // Sensors and provenance appear exactly as their records' JSON payloads.
    auto as_json = [](const Payload& p) {
        return json::parse(reinterpret_cast<const char*>(p.head.data()),
                           reinterpret_cast<const char*>(p.head.data() + p.head.size()));
    };
    json sensors = json::array();
    for (const auto& [id, sensor] : s.sensors)
        sensors.push_back(as_json(encode(sensor)));
    json counts = json::array();
    for (const auto& [key, c] : s.counts)
        counts.push_back({{"type", type_name(key.first)},
                          {"sensor", key.second == kNoSensor ? json(nullptr) : json(key.second)},
                          {"records", c.records},
                          {"payload_bytes", c.payload_bytes}});
    json provenance = json::array();
    for (const auto& p : s.provenance)
        provenance.push_back(as_json(encode(p)));
    json j = {{"schema", "slamfuse.info/1"},
              {"version", std::to_string(kVersionMajor) + "." + std::to_string(s.version_minor)},
              {"bytes", s.good_bytes},
              {"mapped", s.mapped},
              {"info", as_json(encode(s.info))},
              {"provenance", provenance},
              {"sensors", sensors},
              {"records", s.records},
              {"frames", s.frames},
              {"counts", counts},
              {"complete", s.complete},
              {"last_good_offset", s.good_bytes}};
    if (s.has_stamps)
        j["time"] = {{"first_ns", s.first_stamp_ns},
                     {"last_ns", s.last_stamp_ns},
                     {"span_s", (s.last_stamp_ns - s.first_stamp_ns) * 1e-9}};
    if (!s.error.empty()) j["error"] = s.error;
    return j.dump(2) + "\n";
}

} // namespace slamfuse::stream
