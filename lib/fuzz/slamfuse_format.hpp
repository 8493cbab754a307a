#pragma once
// SLAMFuse's own config format (its image_filter branch: SLAMBenchConfiguration::readConfiguration and
// CameraSensor::Enhance), read into native rules: docs/fuzz-config.md, "SLAMFuse's format".
#include "fuzz/config.hpp"

#include <nlohmann/json_fwd.hpp>

namespace slamfuse::fuzz {

/// SLAMFuse frame ids count the frames delivered from 1; ours count from 0.
inline constexpr std::uint64_t kSlamfuseFirstId = 1;

/// {"frames": [...], "sensor_settings"?: {...}, "seed"?: n}. What SLAMFuse skips (pointcloud filters,
/// unknown names, entries it never reaches) goes into Config::warnings. Throws ConfigError.
Config parse_slamfuse_format(const nlohmann::json& j);

} // namespace slamfuse::fuzz
