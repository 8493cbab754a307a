#include "fuzz/fuzzer.hpp"

#include "fuzz/catalogue.hpp"
#include "fuzz/images.hpp"
#include "fuzz/imu.hpp"
#include "fuzz/lidar.hpp"
#include "fuzz/rng.hpp"
#include "stream/pixels.hpp"
#include "stream/reader.hpp"
#include "stream/stage.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

namespace slamfuse::fuzz {

using stream::RecordType;
using stream::SensorInfo;
using stream::SensorKind;

/// One rule bound to one sensor.
struct Fuzzer::Binding {
    std::size_t rule = 0;
    std::uint16_t seed_sensor = 0;            // the pair's id for stereo "together": both sides draw alike
    std::map<std::uint64_t, double> position; // ramps: where each selected frame lies, 0..1
};

struct Fuzzer::SensorState {
    std::vector<Binding> bindings;
    std::size_t history_depth = 0; // frames of original data kept (delay, duplicate)
    std::deque<std::vector<std::byte>> history;
    std::shared_ptr<ImageBuffers> images; // image and depth results, reused frame after frame
    stream::PixelBuffer pixels;           // an encoded image's decoded pixels, reused frame after frame
};

namespace {

struct Applied {
    const Rule* rule;
    const PerturbationConfig* perturbation;
    Family family;
    Values values;
    std::uint64_t seed;
};

std::vector<ImageStep> steps_of(const std::vector<Applied>& applied, Family family) {
    std::vector<ImageStep> steps;
    for (const Applied& a : applied)
        if (a.family == family) steps.push_back({&a.perturbation->kind, &a.values, a.seed});
    return steps;
}

bool fits(Family family, SensorKind kind) {
    switch (family) {
    case Family::Camera:
        return kind == SensorKind::Camera || kind == SensorKind::StereoPair;
    case Family::Depth:
        return kind == SensorKind::Depth;
    case Family::Lidar:
        return kind == SensorKind::Lidar;
    case Family::Imu:
        return kind == SensorKind::Imu;
    case Family::Stream:
        return true;
    }
    return false;
}

bool names(const std::vector<std::string>& list, const std::string& value) {
    return std::find(list.begin(), list.end(), value) != list.end();
}

bool rule_matches(const Rule& rule, const SensorInfo& s) {
    return names(rule.sensors, s.name) || names(rule.kinds, stream::to_string(s.kind));
}

double max_value(const Param& p) {
    double m = p.value;
    if (p.mode == Param::Mode::Ramp) m = std::max(p.from, p.to);
    if (p.mode == Param::Mode::PerFrame) {
        m = p.fallback.value_or(0);
        for (const auto& [id, v] : p.per_frame)
            m = std::max(m, v);
    }
    return m;
}

std::string describe(const Param& p) {
    std::ostringstream os;
    switch (p.mode) {
    case Param::Mode::Constant:
        os << p.value;
        break;
    case Param::Mode::Ramp:
        os << "ramp " << p.from << " -> " << p.to;
        break;
    case Param::Mode::PerFrame:
        os << "per frame (" << p.per_frame.size() << " values";
        if (p.fallback) os << ", else " << *p.fallback;
        os << ")";
        break;
    }
    return os.str();
}

/// "3-8, 20, 22-25" for a sorted list of ids.
std::string id_ranges(const std::vector<std::uint64_t>& ids) {
    std::ostringstream os;
    for (std::size_t i = 0; i < ids.size();) {
        std::size_t j = i;
        while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1)
            ++j;
        os << (i ? ", " : "") << ids[i];
        if (j > i) os << "-" << ids[j];
        i = j + 1;
    }
    return os.str();
}

} // namespace

Fuzzer::Fuzzer(Config config, std::optional<StreamIndex> index)
    : config_(std::move(config)), index_(std::move(index)) {
    for (std::size_t i = 0; i < config_.rules.size(); ++i) {
        const Rule& rule = config_.rules[i];
        for (const auto& p : rule.perturb) {
            const KindSpec* spec = find_kind(p.kind);
            for (const auto& kind : rule.kinds) {
                const SensorKind k = stream::sensor_kind_from_string(kind);
                if (!fits(spec->family, k))
                    throw ConfigError(p.path + ".kind", p.kind + " perturbs " + to_string(spec->family) +
                                                            " data, not " + kind + " sensors");
            }
        }
        selections_.emplace_back(rule.frames, derive_seed(config_.seed, {0xF7A3E5ull, i}),
                                 index_ ? &*index_ : nullptr);
    }
    if (needs_index(config_) && !index_)
        throw ConfigError("$",
                          "random windows and ramps need the whole stream first: give a file (-i FILE or "
                          "< FILE), not a pipe");
}

Fuzzer::~Fuzzer() = default;

bool Fuzzer::needs_index(const Config& config) {
    for (const auto& rule : config.rules) {
        if (rule.frames.random_windows) return true;
        for (const auto& p : rule.perturb)
            for (const auto& [name, param] : p.params)
                if (param.is_ramp()) return true;
    }
    return false;
}

Fuzzer::SensorState& Fuzzer::state_for(std::uint16_t id, const std::map<std::uint16_t, SensorInfo>& sensors) {
    auto& slot = sensors_[id];
    if (slot) return *slot;
    slot = std::make_unique<SensorState>();
    SensorState& state = *slot;
    const auto found = sensors.find(id);
    if (found == sensors.end()) return state;
    const SensorInfo& sensor = found->second;

    for (std::size_t r = 0; r < config_.rules.size(); ++r) {
        const Rule& rule = config_.rules[r];
        std::vector<std::uint16_t> seeds; // one entry per way the rule reaches this sensor
        if (rule_matches(rule, sensor)) seeds.push_back(id);
        if (sensor.kind == SensorKind::Camera)
            for (const auto& [pid, pair] : sensors) {
                if (pair.kind != SensorKind::StereoPair || !rule_matches(rule, pair)) continue;
                const auto side =
                    std::find(pair.members.begin(), pair.members.end(), id) - pair.members.begin();
                if (side >= static_cast<long>(pair.members.size())) continue;
                if (rule.stereo == StereoMode::Together)
                    seeds.push_back(pid);
                else if (rule.stereo == StereoMode::Independent)
                    seeds.push_back(id);
                else if ((rule.stereo == StereoMode::Left) == (side == 0))
                    seeds.push_back(id);
            }
        if (seeds.empty() || sensor.kind == SensorKind::StereoPair) continue;
        for (const auto& p : rule.perturb) {
            const Family family = find_kind(p.kind)->family;
            if (!fits(family, sensor.kind))
                throw ConfigError(p.path + ".kind", p.kind + " perturbs " + to_string(family) +
                                                        " data; sensor \"" + sensor.name + "\" is a " +
                                                        stream::to_string(sensor.kind));
            if (family == Family::Camera && sensor.kind == SensorKind::Camera &&
                sensor.format != stream::PixelFormat::Mono8 && sensor.format != stream::PixelFormat::Rgb8 &&
                sensor.format != stream::PixelFormat::Bgr8)
                throw ConfigError(p.path + ".kind", p.kind + " needs 8-bit images; sensor \"" + sensor.name +
                                                        "\" is " + stream::to_string(sensor.format));
            if (p.kind == "delay")
                state.history_depth =
                    std::max(state.history_depth, static_cast<std::size_t>(max_value(p.params.at("frames"))));
            if (p.kind == "duplicate") state.history_depth = std::max<std::size_t>(state.history_depth, 1);
        }
        for (std::uint16_t seed_sensor : seeds) {
            Binding b;
            b.rule = r;
            b.seed_sensor = seed_sensor;
            if (index_) {
                std::vector<std::uint64_t> chosen;
                const auto frames = index_->frames.find(id);
                if (frames != index_->frames.end())
                    for (const auto& [frame, stamp] : frames->second)
                        if (selections_[r].selects(frame,
                                                   static_cast<double>(stamp - index_->first_ns) * 1e-9))
                            chosen.push_back(frame);
                for (std::size_t k = 0; k < chosen.size(); ++k)
                    b.position[chosen[k]] =
                        chosen.size() > 1 ? static_cast<double>(k) / static_cast<double>(chosen.size() - 1)
                                          : 0.0;
            }
            state.bindings.push_back(std::move(b));
        }
    }
    return state;
}

void Fuzzer::bind_all(const std::map<std::uint16_t, SensorInfo>& sensors) {
    for (const auto& [id, s] : sensors)
        state_for(id, sensors);
    for (const auto& rule : config_.rules)
        for (std::size_t i = 0; i < rule.sensors.size(); ++i) {
            const bool found = std::any_of(sensors.begin(), sensors.end(),
                                           [&](const auto& s) { return s.second.name == rule.sensors[i]; });
            if (!found) {
                std::string list;
                for (const auto& [id, s] : sensors)
                    list += (list.empty() ? "" : ", ") + s.name;
                throw ConfigError(rule.path + ".sensors[" + std::to_string(i) + "]",
                                  "no sensor named \"" + rule.sensors[i] +
                                      "\" in the stream (sensors: " + list + ")");
            }
        }
}

std::vector<std::string>
Fuzzer::unmatched_sensor_names(const std::map<std::uint16_t, SensorInfo>& sensors) const {
    std::vector<std::string> out;
    for (const auto& rule : config_.rules)
        for (const auto& name : rule.sensors)
            if (std::none_of(sensors.begin(), sensors.end(),
                             [&](const auto& s) { return s.second.name == name; }))
                out.push_back(name);
    return out;
}

void Fuzzer::process(const stream::Record& record, const stream::Reader& reader, stream::StageOutput& out) {
    const auto& h = record.header;
    if (!stream::is_sensor_data(h.type)) {
        out.forward(record);
        return;
    }
    if (!t0_ns_) t0_ns_ = index_ ? index_->first_ns : h.stamp_ns;
    SensorState& state = state_for(h.sensor_id, reader.sensors());
    const double time_s = static_cast<double>(h.stamp_ns - *t0_ns_) * 1e-9;

    std::vector<Applied> applied;
    for (const Binding& b : state.bindings) {
        if (!selections_[b.rule].selects(h.frame_id, time_s)) continue;
        const Rule& rule = config_.rules[b.rule];
        const auto pos = b.position.find(h.frame_id);
        const double position = pos == b.position.end() ? 0.0 : pos->second;
        for (std::size_t j = 0; j < rule.perturb.size(); ++j) {
            const PerturbationConfig& p = rule.perturb[j];
            Applied a{&rule,
                      &p,
                      find_kind(p.kind)->family,
                      {},
                      derive_seed(config_.seed, {b.rule, j, b.seed_sensor, h.frame_id})};
            bool complete = true;
            for (const auto& [name, param] : p.params) {
                const auto v = param.at(h.frame_id, position);
                if (!v)
                    complete = false;
                else
                    a.values[name] = *v;
            }
            if (complete) applied.push_back(std::move(a));
        }
    }

    auto remember = [&] {
        if (state.history_depth == 0) return;
        state.history.emplace_back(record.payload.begin(), record.payload.end());
        while (state.history.size() > state.history_depth)
            state.history.pop_front();
    };
    if (applied.empty()) {
        out.forward(record);
        remember();
        return;
    }

    // Stream perturbations first: they choose which data goes out and when.
    stream::RecordMeta meta = record.meta();
    std::span<const std::byte> source = record.payload;
    std::vector<std::byte> held; // earlier data chosen by duplicate or delay (the history moves on below)
    bool dropped = false;
    for (const Applied& a : applied) {
        if (a.family != Family::Stream) continue;
        const std::string& kind = a.perturbation->kind;
        Rng rng(a.seed);
        if (kind == "drop")
            dropped = true;
        else if (kind == "duplicate" && !state.history.empty())
            source = held = state.history.back();
        else if (kind == "delay") {
            const auto k = static_cast<std::size_t>(get(a.values, "frames"));
            if (state.history.size() >= k)
                source = held = state.history[state.history.size() - k];
            else
                dropped = true; // no data from that far back yet
        } else if (kind == "timestamp_jitter")
            meta.stamp_ns += std::llround(rng.normal(0, get(a.values, "stddev_s")) * 1e9);
        else if (kind == "timestamp_offset")
            meta.stamp_ns += std::llround(get(a.values, "offset_s") * 1e9);
    }
    remember();
    for (const Applied& a : applied)
        out.writer().write(stream::RecordMeta{h.sensor_id, h.frame_id, meta.stamp_ns},
                           stream::Perturbation{a.rule->name, a.perturbation->kind, a.values});
    if (dropped) {
        return;
    }

    stream::Record working = record;
    working.payload = source;
    const bool content = std::any_of(applied.begin(), applied.end(),
                                     [](const Applied& a) { return a.family != Family::Stream; });
    if (!content) {
        out.writer().write(record.type(), meta, stream::Payload{{}, source});
        return;
    }
    const RecordType type = record.type();
    // A perturbed image goes out raw (an encoded one is decoded once here): lossless, and no PNG/JPEG
    // encoder in the pipeline's way (docs/fuzz-config.md).
    if (type == RecordType::Image) {
        const stream::Image image = stream::pixels(working, state.pixels);
        if (!state.images) state.images = make_image_buffers();
        const stream::Image out_image =
            image_perturbations().camera(*state.images, image, steps_of(applied, Family::Camera),
                                         image.format == stream::PixelFormat::Rgb8);
        out.writer().write(RecordType::Image, meta, stream::encode(out_image));
    } else if (type == RecordType::Depth) {
        const stream::Image image = stream::pixels(working, state.pixels);
        const double scale =
            image.format == stream::PixelFormat::Depth16
                ? (image.depth_scale > 0 ? image.depth_scale : reader.sensor(h.sensor_id).depth_scale)
                : 1.0;
        if (scale <= 0) throw std::runtime_error("depth record without a depth scale");
        if (image.format != stream::PixelFormat::Depth16 && image.format != stream::PixelFormat::Mono16 &&
            image.format != stream::PixelFormat::Depth32F)
            throw std::runtime_error("depth perturbations need 16-bit or float depth, not " +
                                     stream::to_string(image.format));
        if (!state.images) state.images = make_image_buffers();
        const stream::Image out_image =
            image_perturbations().depth(*state.images, image, scale, steps_of(applied, Family::Depth));
        out.writer().write(RecordType::Depth, meta, stream::encode(out_image));
    } else if (type == RecordType::PointCloud) {
        const auto cloud = stream::decode<stream::PointCloud>(working);
        std::vector<stream::Point> points(cloud.points.begin(), cloud.points.end());
        for (const Applied& a : applied)
            if (a.family == Family::Lidar) perturb_lidar(a.perturbation->kind, a.values, points, a.seed);
        out.writer().write(meta, stream::PointCloud{points});
    } else if (type == RecordType::Imu) {
        const auto batch = stream::decode<stream::ImuBatch>(working);
        std::vector<stream::ImuSample> samples(batch.samples.begin(), batch.samples.end());
        for (const Applied& a : applied)
            if (a.family == Family::Imu) perturb_imu(a.perturbation->kind, a.values, samples, a.seed);
        out.writer().write(meta, stream::ImuBatch{samples});
    } else {
        out.writer().write(record.type(), meta, stream::Payload{{}, source});
    }
}

std::string Fuzzer::explain(const std::map<std::uint16_t, SensorInfo>& sensors) {
    std::ostringstream os;
    os << "seed " << config_.seed << ", " << config_.rules.size() << " rule(s)";
    if (config_.slamfuse_format)
        os << " (SLAMFuse format: its frame id n, counted from 1, is frame id n - 1 here; frames below are "
              "this stream's ids)";
    if (index_)
        os << "; stream time 0 = first data record, duration "
           << static_cast<double>(index_->last_ns - index_->first_ns) * 1e-9 << " s";
    os << "\n";
    for (const auto& [id, s] : sensors)
        state_for(id, sensors);
    for (std::size_t r = 0; r < config_.rules.size(); ++r) {
        const Rule& rule = config_.rules[r];
        os << "rule \"" << rule.name << "\" (" << rule.path << ")\n";
        if (rule.frames.random_windows && selections_[r].windows().empty())
            os << "  random windows: none (" << rule.frames.random_windows->fraction
               << " of the stream's duration holds no whole window of "
               << rule.frames.random_windows->duration_s << " s)\n";
        for (const auto& w : selections_[r].windows())
            os << "  random window [" << w.start_s << " s, " << w.end_s << " s)\n";
        for (const auto& p : rule.perturb) {
            os << "  " << p.kind;
            for (const auto& [name, param] : p.params)
                os << " " << name << "=" << describe(param);
            os << "\n";
        }
        bool any = false;
        for (const auto& [id, state] : sensors_) {
            for (const Binding& b : state->bindings) {
                if (b.rule != r) continue;
                any = true;
                std::vector<std::uint64_t> ids;
                for (const auto& [frame, pos] : b.position)
                    ids.push_back(frame);
                const auto total = index_ && index_->frames.contains(id) ? index_->frames.at(id).size() : 0;
                os << "  -> " << sensors.at(id).name << " (" << stream::to_string(sensors.at(id).kind)
                   << "): " << ids.size() << " of " << total << " frames"
                   << (ids.empty() ? "" : ": " + id_ranges(ids));
                if (b.seed_sensor != id)
                    os << " [stereo together with " << sensors.at(b.seed_sensor).name << "]";
                os << "\n";
            }
        }
        if (!any) os << "  -> no sensor of this stream\n";
    }
    return os.str();
}

} // namespace slamfuse::fuzz
