#pragma once
// One running instance of an algorithm as slam-run drives it: in this process, or behind the adapter
// protocol in a child process (local or `docker exec`). Timing is measured around the algorithm alone.
#include "algorithm/algorithm.hpp"
#include "algorithm/registry.hpp"

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

namespace slamfuse::run {

/// The algorithm failed (crashed, hung, or threw); the run goes on without it. `kind` is Crashed,
/// Timeout or Error; the message says why.
class AlgorithmFailure : public std::runtime_error {
  public:
    AlgorithmFailure(stream::EventKind kind, const std::string& what)
        : std::runtime_error(what), kind_(kind) {}
    stream::EventKind kind() const { return kind_; }

  private:
    stream::EventKind kind_;
};

/// The algorithm's answer for one record, with what it cost.
struct Step {
    algorithm::Output output;
    stream::Timing timing; // wall/cpu of the algorithm's processing; transport of moving it there and back
};

class Runner {
  public:
    virtual ~Runner() = default;
    /// The algorithm's name (as its adapter reports it, for external ones).
    virtual const std::string& name() const = 0;
    virtual bool consumes(stream::SensorKind kind) const = 0;
    /// Before the first record: the stream's sensors of consumed kinds.
    virtual void begin(const std::map<std::uint16_t, stream::SensorInfo>& sensors) = 0;
    virtual Step process(const stream::Record& record) = 0;
    virtual std::vector<algorithm::FinalPose> finish() = 0;
};

/// Makes a fresh instance (again after a failure, with --restart-on-failure) for an input stream described
/// by `source` (its stream info record).
using RunnerFactory = std::function<std::unique_ptr<Runner>(const stream::StreamInfo& source)>;

/// A built-in algorithm in this process; failures are exceptions thrown by the algorithm (AlgorithmFailure,
/// also when making it throws).
std::unique_ptr<Runner> make_local_runner(const algorithm::AlgorithmInfo& info,
                                          const algorithm::ParamValues& params,
                                          const stream::StreamInfo& source = {});

} // namespace slamfuse::run
