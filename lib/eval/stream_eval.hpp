#pragma once
// Stream mode: the estimates in a stream against its ground truth, plus run and input metrics.
#include "eval/summary.hpp"

#include <functional>

namespace slamfuse::stream {
class Reader;
class StageOutput;
struct Record;
} // namespace slamfuse::stream

namespace slamfuse::eval {

/// Which estimates are evaluated: the final (optimised) ones when the stream has any, else the online
/// ones (Auto); or either, asked for.
enum class PoseChoice { Auto, Online, Final };

struct StreamEvalConfig {
    TrajectoryConfig trajectory;
    PoseChoice poses = PoseChoice::Auto;
    FailureCriteria failure;
    bool input_metrics = true;
    int orb_features = 1000;
    std::function<void(const stream::Record&)> on_record; // told of every record read (a progress line)
};

/// Reads the stream to its end. Ground truth: the poses of the first ground-truth sensor; estimates:
/// the estimated-pose records (those flagged final, or the others: `poses`). Per frame: timing records
/// (wall time), perturbations, events, and input metrics of images, depth images and point clouds.
/// With `emit`, every record is forwarded as it is read, and a metric record per estimated frame
/// (ape, rpe, input metrics, compute_ms) is added before the output is finished. A stream fault
/// propagates (StreamError) after every good record before it was forwarded.
Summary evaluate_stream(stream::Reader& reader, const StreamEvalConfig& config, stream::StageOutput* emit);

} // namespace slamfuse::eval
