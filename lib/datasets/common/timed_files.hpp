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

/// Checks that `right` lists as many images as `left`, at the same stamps (the names say which file is
/// which).
void require_same_stamps(const FileList& left, const std::string& left_name, const FileList& right,
                         const std::string& right_name);

/// The columns of an IMU text file: `columns` fields a line, the stamp in field `stamp` (read by
/// `parse_stamp`), gyro (rad/s) then accelerometer (m/s^2) in the six fields from `first_gyro`.
struct ImuColumns {
    std::size_t columns, stamp, first_gyro;
    std::int64_t (*parse_stamp)(const std::string&);
    const char* expected; // what a line should hold, for the error
};
/// Reads every sample of an IMU file and checks the stamps increase; `stamps` gets them too.
std::vector<stream::ImuSample> read_imu_file(const std::string& path, const ImuColumns& layout,
                                             std::vector<std::int64_t>& stamps);

/// A trajectory file through lib/geometry, its errors as DatasetError.
geometry::Trajectory read_ground_truth(const std::string& path);

/// Writes the ground-truth poses [begin, end) of `gt` as records of `sensor` belonging to `frame`.
void write_poses(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame,
                 const geometry::Trajectory& gt, std::size_t begin, std::size_t end);
/// Writes IMU samples [begin, end) as one batch of `sensor` for `frame`, stamped with the frame's time.
void write_imu(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t frame_stamp,
               const std::vector<stream::ImuSample>& samples, std::size_t begin, std::size_t end);

} // namespace slamfuse::datasets
