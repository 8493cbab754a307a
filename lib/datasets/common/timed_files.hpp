#pragma once
// The timestamped text files of the datasets: image index files, IMU files, ground-truth trajectories.
#include "datasets/common/stamps.hpp"
#include "geometry/trajectory.hpp"
#include "stream/records.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// Images and their stamps, from an index file.
struct FileList {
    std::vector<std::int64_t> stamps;
    std::vector<std::string> files; // full paths
};

/// The columns of an index file: `columns` fields a line, the stamp in field `stamp` (read by `parse`),
/// the file (relative to the index's base folder) in field `file`.
struct IndexColumns {
    std::size_t columns, stamp, file;
    StampParser parse;
    const char* expected; // what a line should hold, for the error
};
/// TUM rgb.txt / depth.txt: `seconds file`.
inline constexpr IndexColumns kSecondsFileIndex{2, 0, 1, parse_seconds_ns, "'timestamp file'"};
/// EuRoC data.csv: `ns file`.
inline constexpr IndexColumns kNanosecondsFileIndex{2, 0, 1, parse_int_ns, "'timestamp file'"};

/// Reads an index; `base` is prepended to each file. Checks the field count, stamps strictly
/// increasing, and that each file exists.
FileList read_file_list(const std::string& path, const std::string& base, const IndexColumns& layout);

/// Checks that `right` lists as many images as `left`, at the same stamps (the names say which file is
/// which).
void require_same_stamps(const FileList& left, const std::string& left_name, const FileList& right,
                         const std::string& right_name);

/// The columns of an IMU text file: `columns` fields a line, the stamp in field `stamp` (read by
/// `parse_stamp`), gyro (rad/s) then accelerometer (m/s^2) in the six fields from `first_gyro`.
struct ImuColumns {
    std::size_t columns, stamp, first_gyro;
    StampParser parse_stamp;
    const char* expected; // what a line should hold, for the error
};
/// Every sample of an IMU file, its stamps checked to increase.
struct ImuSamples {
    std::vector<stream::ImuSample> samples;
    std::vector<std::int64_t> stamps;
    bool empty() const { return samples.empty(); }
};
/// EuRoC imu0/data.csv: `ns wx wy wz ax ay az`.
inline constexpr ImuColumns kEurocImuColumns{7, 0, 1, parse_int_ns, "7 columns (timestamp, w xyz, a xyz)"};
/// UZH-FPV imu.txt: `id seconds wx wy wz ax ay az`.
inline constexpr ImuColumns kUzhFpvImuColumns{8, 1, 2, parse_seconds_ns, "'id timestamp wx wy wz ax ay az'"};
ImuSamples read_imu_file(const std::string& path, const ImuColumns& layout);

/// A trajectory file through lib/geometry, its errors as DatasetError.
geometry::Trajectory read_ground_truth(const std::string& path);

} // namespace slamfuse::datasets
