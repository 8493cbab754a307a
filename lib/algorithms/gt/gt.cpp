// gt: echoes the ground truth as its estimate, the pipeline's oracle: its error must come out exactly 0.
// It is the one algorithm that reads ground truth; with final=true it also returns the same poses as its
// final trajectory, so that the kPoseFinal path has an oracle too.
#include "run/registry.hpp"

#include <stdexcept>

namespace slamfuse::algorithms::gt {
namespace {

class GroundTruth final : public run::Algorithm {
  public:
    explicit GroundTruth(bool final) : final_(final) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        if (sensors.size() != 1)
            throw std::invalid_argument("the stream describes " + std::to_string(sensors.size()) +
                                        " ground-truth sensors; gt needs exactly one");
    }

    run::Output process(const stream::Record& record) override {
        const stream::Pose pose = stream::decode<stream::PoseRecord>(record).pose;
        if (final_) trajectory_.push_back({record.header.frame_id, record.header.stamp_ns, pose});
        return {pose, {}};
    }

    std::vector<run::FinalPose> finish() override { return trajectory_; }

  private:
    bool final_;
    std::vector<run::FinalPose> trajectory_;
};

SLAMFUSE_REGISTER_ALGORITHM(run::AlgorithmInfo{
    .name = "gt",
    .summary = "echoes the ground-truth pose of each frame as its estimate (the oracle: error exactly 0)",
    .sensors = {{stream::SensorKind::GroundTruth, true, "the ground-truth trajectory"}},
    .params = {{"final", "false", "also return the ground truth as the final trajectory (kPoseFinal)"}},
    .make = [](const run::Params& p) { return std::make_unique<GroundTruth>(p.flag("final")); },
});

} // namespace
} // namespace slamfuse::algorithms::gt
