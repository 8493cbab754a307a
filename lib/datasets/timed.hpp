#pragma once
// Lists of timestamped entries read from dataset index files, shared by the readers.
#include "geometry/trajectory.hpp"
#include "stream/records.hpp"
#include "stream/writer.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// `stamp file` lines (TUM rgb.txt/depth.txt: seconds; EuRoC data.csv: ns with `ns_to_s` false).
struct FileList {
    std::vector<std::int64_t> stamps;
    std::vector<std::string> files; // full paths
};
/// Reads an index; `base` is prepended to each file; `ns` says stamps are integer nanoseconds.
/// Checks two fields per line, stamps strictly increasing, and that each file exists.
FileList read_file_list(const std::string& path, const std::string& base, bool ns);

/// A trajectory file through lib/geometry, its errors as DatasetError.
geometry::Trajectory read_ground_truth(const std::string& path);

/// Writes the ground-truth poses [begin, end) of `gt` as records of `sensor` belonging to `frame`.
void write_poses(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame,
                 const geometry::Trajectory& gt, std::size_t begin, std::size_t end);
/// Writes IMU samples [begin, end) as one batch of `sensor` for `frame`, stamped with the frame's time.
void write_imu(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t frame_stamp,
               const std::vector<stream::ImuSample>& samples, std::size_t begin, std::size_t end);

} // namespace slamfuse::datasets
