#pragma once
// The one interface every SLAM algorithm implements, built in or served by an adapter
// (docs/adapter-protocol.md).
//
// Life of an algorithm: the registry makes it from its config (params.hpp); init() gets the descriptions of
// the stream's sensors of the kinds it declared; process() gets each data record of those sensors, one at
// a time in stream order, and answers with a pose for that record's frame when it has one, plus events;
// finish() may return a final trajectory (after global optimisation), recorded with the kPoseFinal flag.
#include "stream/reader.hpp"
#include "stream/records.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::algorithm {

/// A sensor kind the algorithm consumes. Records of other kinds are never given to it.
struct SensorNeed {
    stream::SensorKind kind;
    bool required = true; // the run refuses a stream without one
    std::string help;
};

/// What the algorithm answers for one record.
struct Output {
    std::optional<stream::Pose> pose; // T_world_body at the record's stamp, for the record's frame
    std::vector<stream::Event> events;
};

/// One pose of the final trajectory.
struct FinalPose {
    std::uint64_t frame_id = stream::kNoFrame;
    std::int64_t stamp_ns = 0;
    stream::Pose pose;
};

class Algorithm {
  public:
    virtual ~Algorithm() = default;
    /// Before init(): the input stream's description (dataset, sequence, its extra keys such as KITTI's
    /// `layout`), for an algorithm that treats a dataset as its authors' own loader does. Most ignore it.
    virtual void set_source(const stream::StreamInfo& /*source*/) {}
    /// `sensors`: every described sensor of a declared kind, by id. Throw to refuse them.
    virtual void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) = 0;
    /// One data record. Its payload is valid only during the call (copy what must be kept).
    virtual Output process(const stream::Record& record) = 0;
    /// After the last record: the final trajectory, or nothing.
    virtual std::vector<FinalPose> finish() { return {}; }
};

} // namespace slamfuse::algorithm
