// Parser of the native config format; SLAMFuse's format is read by slamfuse_format.cpp. Every check
// names the JSON path of the offending value.
#include "fuzz/config.hpp"

#include "fuzz/catalogue.hpp"
#include "fuzz/json_checks.hpp"
#include "fuzz/slamfuse_format.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace slamfuse::fuzz {

using json = nlohmann::json;

std::optional<double> Param::at(std::uint64_t frame_id, double position) const {
    switch (mode) {
    case Mode::Constant:
        return value;
    case Mode::Ramp:
        return from + (to - from) * position;
    case Mode::PerFrame: {
        const auto it = per_frame.find(frame_id);
        if (it != per_frame.end()) return it->second;
        return fallback;
    }
    }
    return std::nullopt;
}

namespace {

void expect_object(const json& j, const std::string& path, const std::set<std::string>& allowed) {
    if (!j.is_object()) fail(path, "expected an object, got " + type_of(j));
    for (const auto& [key, value] : j.items())
        if (!allowed.contains(key)) {
            std::string list;
            for (const auto& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            fail(path + "." + key, "unknown key (allowed: " + list + ")");
        }
}

double number(const json& j, const std::string& path) {
    if (!j.is_number()) fail(path, "expected a number, got " + type_of(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "expected a finite number");
    return v;
}

std::uint64_t count(const json& j, const std::string& path) {
    if (!j.is_number_integer() || j.get<std::int64_t>() < 0)
        fail(path, "expected a non-negative integer, got " + (j.is_number() ? j.dump() : type_of(j)));
    return j.get<std::uint64_t>();
}

std::string text(const json& j, const std::string& path) {
    if (!j.is_string()) fail(path, "expected a string, got " + type_of(j));
    return j.get<std::string>();
}

const json* find(const json& j, const char* key) {
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
}

/// A value checked against its spec: in range, integer where required.
double checked(const ParamSpec& spec, const json& j, const std::string& path) {
    return in_range(spec, number(j, path), path);
}

Param parse_param(const ParamSpec& spec, const json& j, const std::string& path) {
    Param p;
    if (j.is_number()) {
        p.value = checked(spec, j, path);
        return p;
    }
    if (!j.is_object())
        fail(path, "expected a number, {\"ramp\": [from, to]} or {\"per_frame\": ...}, got " + type_of(j));
    if (find(j, "ramp")) {
        expect_object(j, path, {"ramp"});
        const json& r = j["ramp"];
        if (!r.is_array() || r.size() != 2) fail(path + ".ramp", "expected [from, to]");
        p.mode = Param::Mode::Ramp;
        p.from = checked(spec, r[0], path + ".ramp[0]");
        p.to = checked(spec, r[1], path + ".ramp[1]");
        if (spec.integer)
            fail(path + ".ramp", spec.name + " is an integer parameter; use per_frame values instead");
        return p;
    }
    if (find(j, "per_frame")) {
        expect_object(j, path, {"per_frame", "default"});
        p.mode = Param::Mode::PerFrame;
        const json& m = j["per_frame"];
        const std::string mp = path + ".per_frame";
        if (m.is_object()) {
            for (const auto& [key, value] : m.items()) {
                std::uint64_t id = 0;
                try {
                    std::size_t used = 0;
                    id = std::stoull(key, &used);
                    if (used != key.size()) throw std::invalid_argument(key);
                } catch (const std::exception&) {
                    fail(mp + "." + key, "frame ids are non-negative integers");
                }
                p.per_frame[id] = checked(spec, value, mp + "." + key);
            }
        } else if (m.is_array()) {
            for (std::size_t i = 0; i < m.size(); ++i) {
                const std::string ip = mp + "[" + std::to_string(i) + "]";
                if (!m[i].is_array() || m[i].size() != 2) fail(ip, "expected [frame_id, value]");
                p.per_frame[count(m[i][0], ip + "[0]")] = checked(spec, m[i][1], ip + "[1]");
            }
        } else {
            fail(mp, "expected an object {\"frame id\": value} or an array of [frame_id, value]");
        }
        if (const json* d = find(j, "default")) p.fallback = checked(spec, *d, path + ".default");
        return p;
    }
    fail(path, "expected a number, {\"ramp\": [from, to]} or {\"per_frame\": ...}");
}

PerturbationConfig parse_perturbation(const std::string& kind, const json& params, const std::string& path,
                                      const std::string& kind_path) {
    const KindSpec* spec = find_kind(kind);
    if (!spec) {
        std::string list;
        for (const auto& k : catalogue())
            list += (list.empty() ? "" : ", ") + k.name;
        fail(kind_path, "unknown perturbation \"" + kind + "\" (known: " + list + ")");
    }
    PerturbationConfig out;
    out.kind = kind;
    out.path = path;
    std::set<std::string> allowed;
    for (const auto& ps : spec->params)
        allowed.insert(ps.name);
    for (const auto& [key, value] : params.items()) {
        if (key == "kind") continue;
        if (!allowed.contains(key)) {
            std::string list;
            for (const auto& a : allowed)
                list += (list.empty() ? "" : ", ") + a;
            fail(path + "." + key, "unknown parameter of " + kind +
                                       (list.empty() ? " (it takes none)" : " (known: " + list + ")"));
        }
    }
    for (const auto& ps : spec->params) {
        if (const json* v = find(params, ps.name.c_str())) {
            out.params[ps.name] = parse_param(ps, *v, path + "." + ps.name);
        } else if (ps.fallback) {
            out.params[ps.name].value = *ps.fallback;
        } else {
            fail(path, kind + " needs parameter \"" + ps.name + "\" (" + ps.help + ")");
        }
    }
    return out;
}

IdRange parse_id_range(const json& j, const std::string& path) {
    if (!j.is_array() || j.size() != 2) fail(path, "expected [first, last]");
    IdRange r{count(j[0], path + "[0]"), count(j[1], path + "[1]")};
    if (r.last < r.first) fail(path, "last frame id before the first");
    return r;
}

FrameSelector parse_frames(const json& j, const std::string& path) {
    expect_object(j, path, {"ids", "ranges", "times", "every", "random_windows"});
    FrameSelector s;
    if (const json* ids = find(j, "ids")) {
        if (!ids->is_array()) fail(path + ".ids", "expected an array of frame ids");
        for (std::size_t i = 0; i < ids->size(); ++i)
            s.ids.push_back(count((*ids)[i], path + ".ids[" + std::to_string(i) + "]"));
    }
    if (const json* ranges = find(j, "ranges")) {
        if (!ranges->is_array()) fail(path + ".ranges", "expected an array of [first, last]");
        for (std::size_t i = 0; i < ranges->size(); ++i)
            s.id_ranges.push_back(parse_id_range((*ranges)[i], path + ".ranges[" + std::to_string(i) + "]"));
    }
    if (const json* times = find(j, "times")) {
        if (!times->is_array()) fail(path + ".times", "expected an array of [start_s, end_s]");
        for (std::size_t i = 0; i < times->size(); ++i) {
            const std::string ip = path + ".times[" + std::to_string(i) + "]";
            const json& t = (*times)[i];
            if (!t.is_array() || t.size() != 2) fail(ip, "expected [start_s, end_s]");
            TimeRange r{number(t[0], ip + "[0]"), number(t[1], ip + "[1]")};
            if (r.start_s < 0 || r.end_s <= r.start_s) fail(ip, "expected 0 <= start_s < end_s");
            s.time_ranges.push_back(r);
        }
    }
    if (const json* every = find(j, "every")) {
        const std::string ep = path + ".every";
        if (every->is_object()) {
            expect_object(*every, ep, {"n", "offset"});
            if (!find(*every, "n")) fail(ep, "needs \"n\"");
            s.every = count((*every)["n"], ep + ".n");
            s.every_offset = find(*every, "offset") ? count((*every)["offset"], ep + ".offset") : 0;
        } else {
            s.every = count(*every, ep);
            s.every_offset = 0;
        }
        if (*s.every == 0) fail(ep, "every must be at least 1");
        if (*s.every_offset >= *s.every) fail(ep + ".offset", "offset must be below n");
    }
    if (const json* w = find(j, "random_windows")) {
        const std::string wp = path + ".random_windows";
        expect_object(*w, wp, {"duration_s", "fraction"});
        RandomWindows rw;
        if (const json* d = find(*w, "duration_s")) rw.duration_s = number(*d, wp + ".duration_s");
        if (const json* f = find(*w, "fraction")) rw.fraction = number(*f, wp + ".fraction");
        if (rw.duration_s <= 0) fail(wp + ".duration_s", "must be positive");
        if (rw.fraction < 0 || rw.fraction > 1) fail(wp + ".fraction", "must lie in [0, 1]");
        s.random_windows = rw;
    }
    return s;
}

std::vector<std::string> string_list(const json& j, const std::string& path) {
    std::vector<std::string> out;
    if (j.is_string()) return {j.get<std::string>()};
    if (!j.is_array()) fail(path, "expected a string or an array of strings, got " + type_of(j));
    for (std::size_t i = 0; i < j.size(); ++i)
        out.push_back(text(j[i], path + "[" + std::to_string(i) + "]"));
    return out;
}

Rule parse_rule(const json& j, const std::string& path, std::size_t index) {
    expect_object(j, path, {"name", "sensors", "kinds", "frames", "stereo", "perturb"});
    Rule r;
    r.path = path;
    r.name = find(j, "name") ? text(j["name"], path + ".name") : "rule" + std::to_string(index);
    if (const json* s = find(j, "sensors")) r.sensors = string_list(*s, path + ".sensors");
    if (const json* k = find(j, "kinds")) {
        r.kinds = string_list(*k, path + ".kinds");
        static const std::set<std::string> kinds = {"camera", "depth", "stereo-pair", "lidar", "imu"};
        for (std::size_t i = 0; i < r.kinds.size(); ++i)
            if (!kinds.contains(r.kinds[i]))
                fail(path + ".kinds[" + std::to_string(i) + "]",
                     "unknown sensor kind \"" + r.kinds[i] + "\" (camera, depth, stereo-pair, lidar, imu)");
    }
    if (r.sensors.empty() && r.kinds.empty()) fail(path, "a rule needs \"sensors\" or \"kinds\"");
    if (const json* f = find(j, "frames")) r.frames = parse_frames(*f, path + ".frames");
    if (const json* st = find(j, "stereo")) {
        const std::string m = text(*st, path + ".stereo");
        if (m == "together")
            r.stereo = StereoMode::Together;
        else if (m == "independent")
            r.stereo = StereoMode::Independent;
        else if (m == "left")
            r.stereo = StereoMode::Left;
        else if (m == "right")
            r.stereo = StereoMode::Right;
        else
            fail(path + ".stereo", "expected together, independent, left or right");
    }
    const json* p = find(j, "perturb");
    if (!p) fail(path, "a rule needs \"perturb\": [ {\"kind\": ..., params...}, ... ]");
    if (!p->is_array() || p->empty()) fail(path + ".perturb", "expected a non-empty array");
    for (std::size_t i = 0; i < p->size(); ++i) {
        const std::string ip = path + ".perturb[" + std::to_string(i) + "]";
        const json& pj = (*p)[i];
        if (!pj.is_object()) fail(ip, "expected an object, got " + type_of(pj));
        if (!find(pj, "kind")) fail(ip, "needs \"kind\"");
        r.perturb.push_back(parse_perturbation(text(pj["kind"], ip + ".kind"), pj, ip, ip + ".kind"));
    }
    return r;
}

std::uint64_t parse_seed(const json& j) {
    const json* s = find(j, "seed");
    return s ? count(*s, "$.seed") : 0;
}

Config parse_native(const json& j) {
    expect_object(j, "$", {"schema", "seed", "rules"});
    Config c;
    if (const json* s = find(j, "schema")) {
        const std::string v = text(*s, "$.schema");
        if (v != "slamfuse.fuzz/1")
            fail("$.schema", "unsupported schema \"" + v + "\" (this slam-fuzz reads slamfuse.fuzz/1)");
    }
    c.seed = parse_seed(j);
    const json* rules = find(j, "rules");
    if (!rules) fail("$", "needs \"rules\" (or, in SLAMFuse's format, \"frames\")");
    if (!rules->is_array()) fail("$.rules", "expected an array, got " + type_of(*rules));
    for (std::size_t i = 0; i < rules->size(); ++i)
        c.rules.push_back(parse_rule((*rules)[i], "$.rules[" + std::to_string(i) + "]", i));
    return c;
}

} // namespace

Config parse_config(const std::string& json_text) {
    json j;
    try {
        j = json::parse(json_text);
    } catch (const json::exception& e) { // a syntax error, or a number beyond double's range
        throw ConfigError("$", std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) fail("$", "expected an object, got " + type_of(j));
    if (j.contains("frames") && !j.contains("rules")) return parse_slamfuse_format(j);
    return parse_native(j);
}

Config load_config(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError("$", "cannot read config file " + path);
    std::ostringstream os;
    os << in.rdbuf();
    return parse_config(os.str());
}

} // namespace slamfuse::fuzz
