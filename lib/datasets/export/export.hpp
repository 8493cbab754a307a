#pragma once
// slam-convert export: one trajectory of a stream (ground truth, or a run's estimates) as a TUM, KITTI or
// EuRoC file through lib/geometry's writers, the images of a frame range as PNG files and its LiDAR scans
// as PCD files.
#include "geometry/trajectory_io.hpp"
#include "stream/reader.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace slamfuse::datasets {

struct ExportOptions {
    std::string what = "gt"; // "gt" (ground-truth records) or "est" (estimated poses)
    std::string sensor;      // the pose sensor's name; empty = the only one of that kind
    geometry::TrajectoryFormat format = geometry::TrajectoryFormat::Tum;
    std::string output = "-"; // trajectory file, "-" = stdout, "" = none
    std::string times;        // KITTI: also write the stamps here (seconds)
    std::string images_dir;   // PNGs go to DIR/<sensor>/<frame, 6 digits>.png; "" = none
    std::string clouds_dir;   // binary PCDs go to DIR/<sensor>/<frame, 6 digits>-<sec>_<nsec, 9>.pcd
    std::uint64_t first_frame = 0, last_frame = std::numeric_limits<std::uint64_t>::max(); // images, clouds
    std::vector<std::string> image_sensors; // empty = every camera and depth sensor
};

struct ExportReport {
    std::size_t poses = 0, images = 0, clouds = 0;
    std::string sensor;
    bool final_estimates = false; // est: the run's final (kPoseFinal) trajectory was taken
};

/// "A:B" (inclusive, A <= B) of --frames; throws UsageError.
std::pair<std::uint64_t, std::uint64_t> parse_frame_range(const std::string& text);

/// The file name of a scan: "000012-1317000000_050000000.pcd" for frame 12 at 1317.05 s. The stamp
/// (SEC_NSEC, as Newer College names its scans) is what the extracted layout reads back (docs/datasets.md).
std::string cloud_file_name(std::uint64_t frame, std::int64_t stamp_ns);

/// Reads the stream to its end. Throws UsageError for a `what` other than gt or est. Estimates: when the run
/// wrote a final trajectory (kPoseFinal poses), that one, else the per-frame poses. A truncated or corrupt
/// stream throws (StreamError) before any trajectory file is written; PNGs already written stay.
ExportReport export_stream(stream::Reader& reader, const ExportOptions& options);

} // namespace slamfuse::datasets
