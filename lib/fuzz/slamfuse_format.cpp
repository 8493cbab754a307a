#include "fuzz/slamfuse_format.hpp"

#include "fuzz/json_checks.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

namespace slamfuse::fuzz {

using json = nlohmann::json;

namespace {

std::string at(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}

std::string ids(const IdRange& r) {
    return r.first == r.last ? std::to_string(r.first)
                             : std::to_string(r.first) + "-" + std::to_string(r.last);
}

std::uint64_t natural(const json& j, const std::string& path) {
    if (!j.is_number_integer() || j.get<std::int64_t>() < 0)
        fail(path, "expected a non-negative integer, got " + (j.is_number() ? j.dump() : type_of(j)));
    return j.get<std::uint64_t>();
}

std::uint64_t frame_id(const json& j, const std::string& path) {
    const std::uint64_t id = natural(j, path);
    if (id < kSlamfuseFirstId) fail(path, "SLAMFuse frame ids count from 1 (id 1 = the first frame)");
    return id;
}

/// The fields of SLAMFuse's FilterSettings that its camera filters read; each is 0 when absent.
struct CameraSettings {
    double mean = 0, standard_deviation = 0, kernel_size = 0, brightness = 0, contrast = 0;
    std::string path; // of the camera's settings object, for messages
};

/// Checks every sensor's settings (numbers; integers where SLAMFuse reads an int) and returns the
/// camera's, each value as SLAMFuse holds it (FilterSettings: float, or int). `settings` may be null:
/// then every field is 0.
CameraSettings read_settings(const json* settings, const std::string& path,
                             std::vector<std::string>& warnings) {
    static const std::set<std::string> fields = {
        "mean",    "standard_deviation", "kernel_size", "brightness", "contrast",
        "density", "saturation",         "width",       "height",     "value"};
    static const std::set<std::string> integers = {"kernel_size", "width", "height"};
    CameraSettings camera;
    camera.path = path + ".camera";
    if (!settings) return camera;
    if (!settings->is_object())
        fail(path, "expected an object of sensor settings, got " + type_of(*settings));
    for (const auto& [sensor, values] : settings->items()) {
        const std::string sp = path + "." + sensor;
        if (!values.is_object())
            fail(sp, "expected an object of settings, got " + type_of(values) +
                         " (keys are sensor names: {\"camera\": {\"kernel_size\": 5, ...}})");
        for (const auto& [name, v] : values.items()) {
            const std::string vp = sp + "." + name;
            if (!fields.contains(name)) {
                warnings.push_back(vp + ": unknown setting, ignored (as SLAMFuse ignores it)");
                continue;
            }
            if (!v.is_number()) fail(vp, "expected a number, got " + type_of(v));
            if (integers.contains(name) && !v.is_number_integer())
                fail(vp, name + " is an integer in SLAMFuse, got " + v.dump());
            if (sensor != "camera") continue;
            const double raw = v.get<double>(); // beyond a float's range: refused or clamped below
            const double x = std::abs(raw) < 3e38 ? static_cast<float>(raw) : raw;
            if (name == "mean") camera.mean = x;
            if (name == "standard_deviation") camera.standard_deviation = x;
            if (name == "kernel_size") camera.kernel_size = x;
            if (name == "brightness") camera.brightness = x;
            if (name == "contrast") camera.contrast = x;
        }
    }
    return camera;
}

/// The SLAMFuse ids an entry covers. SLAMFuse takes `id` when an entry has both; neither: it never applies.
std::optional<IdRange> entry_span(const json& entry, const std::string& path,
                                  std::vector<std::string>& warnings) {
    const auto id = entry.find("id");
    const auto range = entry.find("id_range");
    if (id != entry.end()) {
        if (range != entry.end())
            warnings.push_back(path + ".id_range: ignored; SLAMFuse takes \"id\" when an entry has both");
        const std::uint64_t n = frame_id(*id, path + ".id");
        return IdRange{n, n};
    }
    if (range == entry.end()) {
        warnings.push_back(path + ": no \"id\" or \"id_range\"; SLAMFuse never applies it");
        return std::nullopt;
    }
    const std::string rp = path + ".id_range";
    if (!range->is_array() || range->size() != 2) fail(rp, "expected [first, last]");
    const IdRange r{frame_id((*range)[0], rp + "[0]"), frame_id((*range)[1], rp + "[1]")};
    if (r.last < r.first) fail(rp, "last frame id before the first");
    return r;
}

/// The parts of `span` that no earlier span covers.
std::vector<IdRange> uncovered(const IdRange& span, const std::vector<IdRange>& earlier) {
    std::vector<IdRange> pieces{span};
    for (const IdRange& e : earlier) {
        std::vector<IdRange> next;
        for (const IdRange& p : pieces) {
            if (e.last < p.first || e.first > p.last) {
                next.push_back(p);
                continue;
            }
            if (p.first < e.first) next.push_back({p.first, e.first - 1});
            if (e.last < p.last) next.push_back({e.last + 1, p.last});
        }
        pieces = std::move(next);
    }
    return pieces;
}

/// A setting read into parameter `param` of a perturbation.
struct Setting {
    std::string param, field;
    double value;
};

PerturbationConfig perturbation(const std::string& kind, const std::vector<Setting>& settings,
                                const std::string& settings_path, const std::string& filter_path) {
    PerturbationConfig p{kind, {}, filter_path};
    for (const ParamSpec& ps : find_kind(kind)->params) {
        const auto s = std::find_if(settings.begin(), settings.end(),
                                    [&](const Setting& x) { return x.param == ps.name; });
        p.params[ps.name].value = s == settings.end()
                                      ? ps.fallback.value_or(0)
                                      : in_range(ps, s->value, settings_path + "." + s->field);
    }
    return p;
}

/// SLAMFuse's camera filters (CameraSensor::Enhance) as perturbations; nullopt for one it skips.
std::optional<PerturbationConfig> camera_filter(const std::string& name, const CameraSettings& s,
                                                const std::string& path, std::vector<std::string>& warnings) {
    if (name == "blur") {
        if (s.kernel_size == 0)
            fail(s.path + ".kernel_size",
                 "kernel_size is 0 (also when absent): cv::blur refuses a 0 x 0 box and "
                 "SLAMFuse would abort; give kernel_size >= 1");
        return perturbation("blur", {{"k", "kernel_size", s.kernel_size}}, s.path, path);
    }
    if (name == "brightness") // beyond +-255 every pixel saturates either way
        return perturbation("brightness", {{"delta", "brightness", std::clamp(s.brightness, -255.0, 255.0)}},
                            s.path, path);
    if (name == "contrast") return perturbation("contrast", {{"c", "contrast", s.contrast}}, s.path, path);
    if (name == "noise")
        return perturbation(
            "slamfuse_noise",
            {{"mean", "mean", s.mean}, {"stddev", "standard_deviation", s.standard_deviation}}, s.path, path);
    if (name != "nothing")
        warnings.push_back(path + ": SLAMFuse has no camera filter \"" + name +
                           "\"; skipped, as SLAMFuse skips it");
    return std::nullopt;
}

std::vector<std::string> filter_names(const json& j, const std::string& path) {
    if (!j.is_array()) fail(path, "expected an array of filter names, got " + type_of(j));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < j.size(); ++i) {
        if (!j[i].is_string()) fail(at(path, i), "expected a filter name, got " + type_of(j[i]));
        out.push_back(j[i].get<std::string>());
    }
    return out;
}

} // namespace

Config parse_slamfuse_format(const json& j) {
    Config c;
    c.slamfuse_format = true;
    for (const auto& [key, value] : j.items())
        if (key != "frames" && key != "sensor_settings" && key != "seed")
            c.warnings.push_back("$." + key +
                                 ": ignored (SLAMFuse reads \"frames\" and \"sensor_settings\")");
    if (j.contains("seed")) c.seed = natural(j["seed"], "$.seed");
    const json* top = j.contains("sensor_settings") ? &j["sensor_settings"] : nullptr;
    const CameraSettings top_camera = read_settings(top, "$.sensor_settings", c.warnings);
    const json& frames = j["frames"];
    if (!frames.is_array()) fail("$.frames", "expected an array, got " + type_of(frames));

    std::vector<IdRange> earlier; // SLAMFuse ids of the entries before, in order
    std::vector<std::string> earlier_paths;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const std::string path = at("$.frames", i);
        const json& entry = frames[i];
        if (!entry.is_object()) fail(path, "expected an object, got " + type_of(entry));
        const auto span = entry_span(entry, path, c.warnings);
        const auto own = entry.find("sensor_settings");
        // its own settings, else the top-level ones; with neither, the messages point at the entry
        const CameraSettings settings = own != entry.end()
                                            ? read_settings(&*own, path + ".sensor_settings", c.warnings)
                                        : top ? top_camera
                                              : read_settings(nullptr, path + ".sensor_settings", c.warnings);
        Rule r;
        r.name = "frames[" + std::to_string(i) + "]";
        r.path = path;
        r.kinds = {"camera"};
        for (const auto& [sensor, value] : entry.items()) {
            if (sensor == "id" || sensor == "id_range" || sensor == "sensor_settings") continue;
            const std::string sp = path + "." + sensor;
            const auto names = filter_names(value, sp);
            for (std::size_t k = 0; k < names.size(); ++k) {
                const std::string fp = at(sp, k);
                if (sensor == "camera") {
                    if (auto p = camera_filter(names[k], settings, fp, c.warnings))
                        r.perturb.push_back(std::move(*p));
                } else if (sensor == "pointcloud") {
                    c.warnings.push_back(fp + ": pointcloud filter \"" + names[k] +
                                         "\" is not implemented in SLAMFuse; skipped");
                } else {
                    c.warnings.push_back(fp + ": SLAMFuse filters only \"camera\" images; \"" + names[k] +
                                         "\" on \"" + sensor + "\" skipped");
                }
            }
        }
        if (!span) continue;
        for (std::size_t e = 0; e < earlier.size(); ++e) {
            const IdRange both{std::max(span->first, earlier[e].first),
                               std::min(span->last, earlier[e].last)};
            if (both.first <= both.last)
                c.warnings.push_back(
                    path + ": SLAMFuse frames " + ids(both) + " are also in " + earlier_paths[e] +
                    ", which comes first and wins there (SLAMFuse applies one entry per frame)");
        }
        for (const IdRange& piece : uncovered(*span, earlier))
            r.frames.id_ranges.push_back({piece.first - kSlamfuseFirstId, piece.last - kSlamfuseFirstId});
        earlier.push_back(*span);
        earlier_paths.push_back(path);
        if (!r.perturb.empty() && !r.frames.id_ranges.empty()) c.rules.push_back(std::move(r));
    }
    return c;
}

} // namespace slamfuse::fuzz
