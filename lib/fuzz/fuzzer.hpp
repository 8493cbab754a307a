#pragma once
// The slam-fuzz stage: binds the config's rules to the stream's sensors and perturbs records as they
// pass. Records no rule selects are forwarded untouched (zero copy from a mapped input).
#include "fuzz/config.hpp"
#include "fuzz/selection.hpp"
#include "stream/records.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::stream {
class Reader;
class StageOutput;
struct Record;
} // namespace slamfuse::stream

namespace slamfuse::fuzz {

class Fuzzer {
  public:
    /// Checks the rules against each other (perturbations fit the sensor kinds named). `index` is needed
    /// when needs_index(config); without it time ranges count from the first data record seen.
    Fuzzer(Config config, std::optional<StreamIndex> index);
    ~Fuzzer();

    /// Random windows and ramps are resolved over the whole stream, so they need an index first.
    static bool needs_index(const Config& config);

    /// Binds every rule to the declared sensors now (names must exist, perturbations must fit the
    /// sensors' kinds and formats), so that a mistake is reported before any frame. Throws ConfigError.
    void bind_all(const std::map<std::uint16_t, stream::SensorInfo>& sensors);

    /// Handles one record: forward it, or write its perturbation records and the perturbed data.
    void process(const stream::Record& record, const stream::Reader& reader, stream::StageOutput& out);

    /// Names in the config that matched no sensor of the stream.
    std::vector<std::string>
    unmatched_sensor_names(const std::map<std::uint16_t, stream::SensorInfo>& sensors) const;

    /// What would be applied to which frames (needs the index and the sensors).
    std::string explain(const std::map<std::uint16_t, stream::SensorInfo>& sensors);

  private:
    struct Binding;
    struct SensorState;
    SensorState& state_for(std::uint16_t sensor, const std::map<std::uint16_t, stream::SensorInfo>& sensors);

    Config config_;
    std::optional<StreamIndex> index_;
    std::vector<Selection> selections_; // one per rule
    std::map<std::uint16_t, std::unique_ptr<SensorState>> sensors_;
    std::optional<std::int64_t> t0_ns_;
};

} // namespace slamfuse::fuzz
