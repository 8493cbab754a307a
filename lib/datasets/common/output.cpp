#include "datasets/common/output.hpp"

#include "geometry/se3.hpp"

#include <span>

namespace slamfuse::datasets {

void begin_stream(stream::Writer& writer, const stream::StreamInfo& info,
                  const stream::Provenance& provenance) {
    writer.write(info);
    writer.write(provenance);
}

void write_pose(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t stamp_ns,
                const stream::Pose& pose, stream::RecordType type) {
    writer.write(type, {sensor, frame, stamp_ns}, stream::encode(stream::PoseRecord{pose, 0}));
}

void write_poses(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame,
                 const geometry::Trajectory& gt, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
        write_pose(writer, sensor, frame, gt.stamps_ns[i], geometry::to_stream(gt.poses[i]));
}

void write_imu(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t frame_stamp,
               const std::vector<stream::ImuSample>& samples, std::size_t begin, std::size_t end) {
    if (begin == end) return;
    writer.write(stream::RecordMeta{sensor, frame, frame_stamp},
                 stream::ImuBatch{std::span(samples).subspan(begin, end - begin)});
}

} // namespace slamfuse::datasets
