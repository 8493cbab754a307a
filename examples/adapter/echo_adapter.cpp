// echo-adapter: the smallest complete adapter, built out of tree (README.md beside this file). Its
// algorithm, `echo-gt`, answers each ground-truth record with that pose, delayed by `lag` frames (0: the
// pose itself), so that a run through it has a known error: slam-eval gives APE 0 for lag=0. A wrapper
// around a real system keeps this shape: a config struct, its parameter table, an Algorithm whose init()
// sets the system up from the sensor descriptions, process() feeds it one record and returns its pose.
#include "algorithm/registry.hpp"
#include "run/adapter.hpp"

#include <deque>
#include <stdexcept>

using namespace slamfuse;

namespace {

struct EchoConfig {
    int lag = 0; // frames
};

class EchoGroundTruth final : public algorithm::Algorithm {
  public:
    explicit EchoGroundTruth(const EchoConfig& config) : config_(config) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        if (sensors.size() != 1) throw std::invalid_argument("echo-gt needs exactly one ground-truth sensor");
    }

    algorithm::Output process(const stream::Record& record) override {
        poses_.push_back(stream::decode<stream::PoseRecord>(record).pose);
        if (poses_.size() > static_cast<std::size_t>(config_.lag) + 1) poses_.pop_front();
        return {poses_.front(), {}};
    }

  private:
    EchoConfig config_;
    std::deque<stream::Pose> poses_;
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<EchoConfig>(
    "echo-gt", "answers each ground-truth pose, lag frames late (an out-of-tree adapter example)",
    {{stream::SensorKind::GroundTruth, true, "the ground-truth trajectory"}},
    algorithm::ParamTable<EchoConfig>().integer("lag", &EchoConfig::lag, algorithm::between(0, 1000),
                                                "frames by which the answer lags the ground truth"),
    [](const EchoConfig& c) { return std::make_unique<EchoGroundTruth>(c); }));

} // namespace

int main(int argc, char** argv) {
    return run::adapter_main("echo-adapter", argc, argv);
}
