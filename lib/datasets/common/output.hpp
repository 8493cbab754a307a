#pragma once
// What every reader does the same way: the head of the stream, poses from Eigen, sensor id allocation.
#include "stream/records.hpp"
#include "stream/writer.hpp"

#include <Eigen/Geometry>

namespace slamfuse::datasets {

/// Writes the stream info, then this stage's provenance: the head of every converted stream.
void begin_stream(stream::Writer& writer, const stream::StreamInfo& info,
                  const stream::Provenance& provenance);

/// A 3x4 row-major [R | t] (KITTI calibration) to an isometry; R is re-orthonormalised.
Eigen::Isometry3d from_rows_3x4(const double* m);

/// Writes a ground-truth pose record of sensor `sensor` for `frame` at `stamp_ns`.
void write_pose(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t stamp_ns,
                const stream::Pose& pose, stream::RecordType type = stream::RecordType::GroundTruthPose);

} // namespace slamfuse::datasets
