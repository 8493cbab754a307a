// Metadata payloads as JSON text: stream info, sensors, provenance, perturbation, event, metric.
#include "stream/error.hpp"
#include "stream/reader.hpp"
#include "stream/records.hpp"

#include <nlohmann/json.hpp>

namespace slamfuse::stream {
namespace {

using nlohmann::json;

Payload text_payload(const json& j) {
    const std::string text = j.dump();
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    return {std::vector<std::byte>(p, p + text.size()), {}};
}

json parse(const Record& r, RecordType expected) {
    if (r.type() != expected)
        throw StreamError("decoding a " + type_name(r.header.type) + " record as " +
                              type_name(static_cast<std::uint32_t>(expected)),
                          r.offset);
    try {
        json j = json::parse(reinterpret_cast<const char*>(r.payload.data()),
                             reinterpret_cast<const char*>(r.payload.data() + r.payload.size()));
        if (!j.is_object()) throw std::invalid_argument("not a JSON object");
        return j;
    } catch (const std::exception& e) {
        throw StreamError("bad " + type_name(r.header.type) + " payload: " + e.what(), r.offset);
    }
}

// Decoding a field of the wrong type throws json::type_error; turn every such fault into a StreamError.
template <class F> auto guarded(const Record& r, RecordType expected, F&& f) {
    try {
        return f(parse(r, expected));
    } catch (const StreamError&) {
        throw;
    } catch (const std::exception& e) {
        throw StreamError("bad " + type_name(r.header.type) + " payload: " + e.what(), r.offset);
    }
}

template <class T> void put(json& j, const char* key, const T& value, const T& fallback = T{}) {
    if (!(value == fallback)) j[key] = value;
}
template <class T> void take(const json& j, const char* key, T& value) {
    if (auto it = j.find(key); it != j.end()) it->get_to(value);
}

json pose_json(const Pose& p) {
    return {{"t", p.t}, {"q", p.q}};
}
Pose pose_from(const json& j) {
    Pose p;
    take(j, "t", p.t);
    take(j, "q", p.q);
    return p;
}

} // namespace

Payload encode(const StreamInfo& s) {
    json j = json::object();
    put(j, "dataset", s.dataset);
    put(j, "sequence", s.sequence);
    put(j, "source", s.source);
    put(j, "extra", s.extra);
    return text_payload(j);
}
template <> StreamInfo decode<StreamInfo>(const Record& r) {
    return guarded(r, RecordType::StreamInfo, [](const json& j) {
        StreamInfo s;
        take(j, "dataset", s.dataset);
        take(j, "sequence", s.sequence);
        take(j, "source", s.source);
        take(j, "extra", s.extra);
        return s;
    });
}

// The optional fields of a sensor description, listed once for writing and reading. A field is
// written only when it differs from its default (every default here is the type's zero value).
template <class Sensor, class Visit> void optional_fields(Sensor& s, Visit&& visit) {
    visit("rate_hz", s.rate_hz);
    visit("width", s.width);
    visit("height", s.height);
    visit("camera_model", s.camera_model);
    visit("intrinsics", s.intrinsics);
    visit("distortion_model", s.distortion_model);
    visit("distortion", s.distortion);
    visit("depth_scale", s.depth_scale);
    visit("members", s.members);
    visit("beams", s.beams);
    visit("fov_up_deg", s.fov_up_deg);
    visit("fov_down_deg", s.fov_down_deg);
    visit("min_range", s.min_range);
    visit("max_range", s.max_range);
    visit("gyro_noise", s.gyro_noise);
    visit("gyro_random_walk", s.gyro_random_walk);
    visit("accel_noise", s.accel_noise);
    visit("accel_random_walk", s.accel_random_walk);
    visit("reference", s.reference);
    visit("algorithm", s.algorithm);
    visit("extra", s.extra);
}

Payload encode(const SensorInfo& s) {
    const SensorInfo d;
    json j = {{"id", s.id}, {"kind", to_string(s.kind)}, {"name", s.name}};
    if (!(s.T_body_sensor == d.T_body_sensor)) j["T_body_sensor"] = pose_json(s.T_body_sensor);
    if (s.width != 0 || s.format != d.format) j["format"] = to_string(s.format);
    optional_fields(s, [&](const char* key, const auto& value) { put(j, key, value); });
    return text_payload(j);
}
template <> SensorInfo decode<SensorInfo>(const Record& r) {
    return guarded(r, RecordType::SensorInfo, [](const json& j) {
        SensorInfo s;
        s.id = j.at("id").get<std::uint16_t>();
        s.kind = sensor_kind_from_string(j.at("kind").get<std::string>());
        take(j, "name", s.name);
        if (j.contains("T_body_sensor")) s.T_body_sensor = pose_from(j.at("T_body_sensor"));
        if (j.contains("format")) s.format = pixel_format_from_string(j.at("format").get<std::string>());
        optional_fields(s, [&](const char* key, auto& value) { take(j, key, value); });
        return s;
    });
}

Payload encode(const Provenance& p) {
    return text_payload(
        {{"tool", p.tool}, {"version", p.version}, {"args", p.args}, {"started_utc", p.started_utc}});
}
template <> Provenance decode<Provenance>(const Record& r) {
    return guarded(r, RecordType::Provenance, [](const json& j) {
        Provenance p;
        take(j, "tool", p.tool);
        take(j, "version", p.version);
        take(j, "args", p.args);
        take(j, "started_utc", p.started_utc);
        return p;
    });
}

Payload encode(const Perturbation& p) {
    return text_payload({{"rule", p.rule}, {"kind", p.kind}, {"params", p.params}});
}
template <> Perturbation decode<Perturbation>(const Record& r) {
    return guarded(r, RecordType::Perturbation, [](const json& j) {
        Perturbation p;
        take(j, "rule", p.rule);
        take(j, "kind", p.kind);
        take(j, "params", p.params);
        return p;
    });
}

Payload encode(const Event& e) {
    return text_payload({{"kind", to_string(e.kind)}, {"message", e.message}});
}
template <> Event decode<Event>(const Record& r) {
    return guarded(r, RecordType::Event, [](const json& j) {
        Event e;
        e.kind = event_kind_from_string(j.at("kind").get<std::string>());
        take(j, "message", e.message);
        return e;
    });
}

// Metric values keep their order: [["ape", 0.1], ["rpe", 0.02]].
Payload encode(const Metric& m) {
    return text_payload({{"values", m.values}});
}
template <> Metric decode<Metric>(const Record& r) {
    return guarded(r, RecordType::Metric, [](const json& j) {
        Metric m;
        take(j, "values", m.values);
        return m;
    });
}

} // namespace slamfuse::stream
