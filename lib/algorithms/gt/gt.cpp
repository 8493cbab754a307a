// gt: echoes the ground truth as its estimate, the pipeline's oracle: its error must come out exactly 0.
// It is the one algorithm that reads ground truth; with final=true it also returns the same poses as its
// final trajectory, so that the kPoseFinal path has an oracle too.
#include "algorithm/registry.hpp"

#include <stdexcept>

namespace slamfuse::algorithms::gt {
namespace {

class GroundTruth final : public algorithm::Algorithm {
  public:
    explicit GroundTruth(bool final) : final_(final) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        if (sensors.size() != 1)
            throw std::invalid_argument("the stream describes " + std::to_string(sensors.size()) +
                                        " ground-truth sensors; gt needs exactly one");
    }

    algorithm::Output process(const stream::Record& record) override {
        const stream::Pose pose = stream::decode<stream::PoseRecord>(record).pose;
        if (final_) trajectory_.push_back({record.header.frame_id, record.header.stamp_ns, pose});
        return {pose, {}};
    }

    std::vector<algorithm::FinalPose> finish() override { return trajectory_; }

  private:
    bool final_;
    std::vector<algorithm::FinalPose> trajectory_;
};

struct GtConfig {
    bool final = false;
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<GtConfig>(
    "gt", "echoes the ground-truth pose of each frame as its estimate (the oracle: error exactly 0)",
    {{stream::SensorKind::GroundTruth, true, "the ground-truth trajectory"}},
    algorithm::ParamTable<GtConfig>().flag(
        "final", &GtConfig::final, "also return the ground truth as the final trajectory (kPoseFinal)"),
    [](const GtConfig& c) { return std::make_unique<GroundTruth>(c.final); }));

} // namespace
} // namespace slamfuse::algorithms::gt
