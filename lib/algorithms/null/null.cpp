// null: takes every camera, depth, LiDAR and IMU record and answers nothing. The overhead baseline: what
// slam-run costs around an algorithm that costs nothing.
#include "algorithm/registry.hpp"

namespace slamfuse::algorithms::null {
namespace {

using stream::SensorKind;

class Null final : public algorithm::Algorithm {
  public:
    void init(const std::map<std::uint16_t, stream::SensorInfo>&) override {}
    algorithm::Output process(const stream::Record&) override { return {}; }
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::AlgorithmInfo{
    .name = "null",
    .summary = "consumes every sensor record and emits nothing (the overhead baseline)",
    .sensors = {{SensorKind::Camera, false, "any camera"},
                {SensorKind::StereoPair, false, "any stereo pair"},
                {SensorKind::Depth, false, "any depth camera"},
                {SensorKind::Lidar, false, "any LiDAR"},
                {SensorKind::Imu, false, "any IMU"}},
    .params = {},
    .make = [](const algorithm::ParamValues&) { return std::make_unique<Null>(); },
});

} // namespace
} // namespace slamfuse::algorithms::null
