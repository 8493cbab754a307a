#pragma once
// The slam-fuzz configuration (docs/fuzz-config.md, schema slamfuse.fuzz/1) and its parser.
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamfuse::fuzz {

inline constexpr int kSchemaVersion = 1;

/// A config mistake; `path` is the JSON path of the offending value, e.g. "$.rules[0].perturb[1].k".
class ConfigError : public std::runtime_error {
  public:
    ConfigError(const std::string& path, const std::string& message)
        : std::runtime_error(path + ": " + message), path_(path) {}
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

/// A parameter that may vary per frame: a constant, a linear ramp from the first to the last selected
/// frame, or a value per frame id (frames without one use `fallback`, or skip the perturbation).
struct Param {
    enum class Mode { Constant, Ramp, PerFrame } mode = Mode::Constant;
    double value = 0;        // constant
    double from = 0, to = 0; // ramp
    std::map<std::uint64_t, double> per_frame;
    std::optional<double> fallback;
    /// `position` in [0, 1]: where the frame lies among the selected frames (ramps only).
    std::optional<double> at(std::uint64_t frame_id, double position) const;
    bool is_ramp() const { return mode == Mode::Ramp; }
};

struct PerturbationConfig {
    std::string kind;
    std::map<std::string, Param> params;
    std::string path; // JSON path, for messages
};

struct IdRange {
    std::uint64_t first = 0, last = 0; // inclusive
};
struct TimeRange {
    double start_s = 0, end_s = 0; // seconds from the first data record, [start, end)
};
struct RandomWindows {
    double duration_s = 1;
    double fraction = 0.1; // of the sequence's duration covered, at most
};

/// Which frames a rule selects: the union of everything listed; nothing listed = every frame.
struct FrameSelector {
    std::vector<std::uint64_t> ids;
    std::vector<IdRange> id_ranges;
    std::vector<TimeRange> time_ranges;
    std::optional<std::uint64_t> every, every_offset;
    std::optional<RandomWindows> random_windows;
    bool all() const {
        return ids.empty() && id_ranges.empty() && time_ranges.empty() && !every && !random_windows;
    }
};

/// How a rule that names a stereo pair treats its two cameras.
enum class StereoMode { Together, Independent, Left, Right };

struct Rule {
    std::string name;
    std::vector<std::string> sensors; // sensor names
    std::vector<std::string> kinds;   // sensor kinds ("camera", "lidar", ...)
    FrameSelector frames;
    StereoMode stereo = StereoMode::Together;
    std::vector<PerturbationConfig> perturb;
    std::string path;
};

struct Config {
    int version = kSchemaVersion;
    std::uint64_t seed = 0;
    std::vector<Rule> rules;
    bool slamfuse_format = false;      // read from SLAMFuse's own `frames: [...]` format
    std::vector<std::string> warnings; // "$.path: message": what the config asks for and is not done
};

/// Parses and validates the JSON text of a config (either format). Throws ConfigError.
Config parse_config(const std::string& json_text);
/// Reads the file and parses it; a missing or unreadable file is a ConfigError too.
Config load_config(const std::string& path);

} // namespace slamfuse::fuzz
