#pragma once
// Writing a converted stream: its head, ground-truth poses and IMU batches.
#include "geometry/trajectory.hpp"
#include "stream/records.hpp"
#include "stream/writer.hpp"

#include <cstdint>
#include <vector>

namespace slamfuse::datasets {

/// Writes the stream info, then this stage's provenance: the head of every converted stream.
void begin_stream(stream::Writer& writer, const stream::StreamInfo& info,
                  const stream::Provenance& provenance);

/// Writes a ground-truth pose record of sensor `sensor` for `frame` at `stamp_ns`.
void write_pose(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t stamp_ns,
                const stream::Pose& pose, stream::RecordType type = stream::RecordType::GroundTruthPose);

/// Writes the ground-truth poses [begin, end) of `gt` as records of `sensor` belonging to `frame`.
void write_poses(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame,
                 const geometry::Trajectory& gt, std::size_t begin, std::size_t end);

/// Writes IMU samples [begin, end) as one batch of `sensor` for `frame`, stamped with the frame's time;
/// nothing when the range is empty.
void write_imu(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t frame_stamp,
               const std::vector<stream::ImuSample>& samples, std::size_t begin, std::size_t end);

} // namespace slamfuse::datasets
