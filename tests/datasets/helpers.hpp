#pragma once
// Converting into a stream file and reading it back, for the dataset tests.
#include "datasets/common/convert.hpp"
#include "stream/reader.hpp"
#include "stream/records.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace slamfuse::test {

/// One record, copied out of the reader.
struct Rec {
    stream::RecordType type;
    stream::RecordMeta meta;
    std::vector<std::byte> payload;
};
struct Converted {
    stream::StreamInfo info;
    std::map<std::uint16_t, stream::SensorInfo> sensors;
    std::vector<Rec> records; // data records only (no info, sensors, provenance, end)
    bool complete = false;
    std::vector<std::string> warnings;
    std::uint64_t frames = 0;

    std::vector<const Rec*> of(stream::RecordType type, std::uint16_t sensor) const;
    const stream::SensorInfo& sensor(const std::string& name) const;
};

/// Runs a reader into a temporary stream file and reads that back completely.
Converted convert(const std::function<datasets::ConvertReport(datasets::ConvertContext&)>& reader);
/// Reads a stream file.
Converted read_stream_file(const std::string& path);

stream::PoseRecord pose_of(const Rec& r);
stream::Image image_of(const Rec& r);
std::vector<stream::Point> points_of(const Rec& r);
std::vector<stream::ImuSample> imu_of(const Rec& r);

/// Whitespace/comma-split fields of the non-comment lines of a text file.
std::vector<std::vector<std::string>> text_rows(const std::string& path);
/// Exact decimal seconds text to ns, independent of the library's parser.
std::int64_t seconds_text_to_ns(const std::string& text);

} // namespace slamfuse::test

#include "datasets/readers/euroc.hpp"
#include "datasets/readers/kitti/kitti.hpp"
#include "datasets/readers/tum/tum.hpp"

namespace slamfuse::test {
inline datasets::KittiOptions kitti_options(const std::string& path) {
    datasets::KittiOptions o;
    o.path = path;
    return o;
}
inline datasets::TumOptions tum_options(const std::string& path) {
    datasets::TumOptions o;
    o.path = path;
    return o;
}
inline datasets::EurocOptions euroc_options(const std::string& path, const std::string& gt) {
    datasets::EurocOptions o;
    o.path = path;
    o.groundtruth = gt;
    return o;
}
} // namespace slamfuse::test
