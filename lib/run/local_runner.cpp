#include "errors/errors.hpp"
#include "run/clock.hpp"
#include "run/runner.hpp"

#include <algorithm>

namespace slamfuse::run {

namespace {

class LocalRunner final : public Runner {
  public:
    LocalRunner(const algorithm::AlgorithmInfo& info, const algorithm::ParamValues& params,
                const stream::StreamInfo& source)
        : info_(info) {
        try { // its set-up: loading a model, a vocabulary; a configuration it refuses stays a UsageError
            algorithm_ = info.make(params);
            algorithm_->set_source(source);
        } catch (const UsageError&) {
            throw;
        } catch (const std::exception& e) {
            throw AlgorithmFailure(stream::EventKind::Error, info_.name + ": " + e.what());
        }
    }
    const std::string& name() const override { return info_.name; }
    bool consumes(stream::SensorKind kind) const override { return algorithm::consumes(info_, kind); }

    void begin(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        for (const algorithm::SensorNeed& need : info_.sensors) {
            const bool present = std::any_of(sensors.begin(), sensors.end(),
                                             [&](const auto& s) { return s.second.kind == need.kind; });
            if (need.required && !present)
                throw AlgorithmFailure(stream::EventKind::Error, info_.name + " needs a " +
                                                                     stream::to_string(need.kind) +
                                                                     " sensor and the stream describes none");
        }
        guard([&] { algorithm_->init(sensors); });
    }

    Step process(const stream::Record& record) override {
        Step step;
        stream::prefault(record.payload); // a lazily mapped frame must not fault inside the clock
        guard([&] {
            const Stopwatch clock;
            step.output = algorithm_->process(record);
            step.timing = clock.elapsed();
        });
        return step;
    }

    std::vector<algorithm::FinalPose> finish() override {
        std::vector<algorithm::FinalPose> poses;
        guard([&] { poses = algorithm_->finish(); });
        return poses;
    }

  private:
    template <class F> void guard(F&& f) {
        try {
            f();
        } catch (const std::exception& e) {
            throw AlgorithmFailure(stream::EventKind::Error, info_.name + ": " + e.what());
        }
    }

    const algorithm::AlgorithmInfo& info_;
    std::unique_ptr<algorithm::Algorithm> algorithm_;
};

} // namespace

std::unique_ptr<Runner> make_local_runner(const algorithm::AlgorithmInfo& info,
                                          const algorithm::ParamValues& params,
                                          const stream::StreamInfo& source) {
    return std::make_unique<LocalRunner>(info, params, source);
}

} // namespace slamfuse::run
