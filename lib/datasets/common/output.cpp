#include "datasets/common/output.hpp"

namespace slamfuse::datasets {

void begin_stream(stream::Writer& writer, const stream::StreamInfo& info,
                  const stream::Provenance& provenance) {
    writer.write(info);
    writer.write(provenance);
}

Eigen::Isometry3d from_rows_3x4(const double* m) {
    Eigen::Matrix3d R;
    R << m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(m[3], m[7], m[11]);
    return T;
}

void write_pose(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t stamp_ns,
                const stream::Pose& pose, stream::RecordType type) {
    writer.write(type, {sensor, frame, stamp_ns}, stream::encode(stream::PoseRecord{pose, 0}));
}

} // namespace slamfuse::datasets
