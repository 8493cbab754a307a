#pragma once
// The extracted layouts of Newer College and DARPA SubT that SLAMFuse reads: a folder with LiDAR scans as
// PCD files, camera images, and a ground-truth CSV. `slam-convert newer-college|darpa-subt|rosbag DIR`.
//   DIR/{ouster_scan,lidar,pcd,velodyne}/*.pcd  (the first of these folders that exists)
//   DIR/{images,cam0,infra1,camera,left}/*.png|*.jpg  (likewise; optional)
//   DIR/groundtruth.csv, or --groundtruth FILE (optional)
// Each file's stamp is in its name: `..._SEC_NSEC` (Newer College's cloud_1583836591_182590976.pcd),
// `SEC.FRACTION`, or one integer (ns when >= 1e15, else s). The ground-truth CSV is Newer College's
// `sec,nsec,x,y,z,qx,qy,qz,qw` (a header naming sec and nsec) or a TUM/EuRoC file. Frames as for bags
// (common/timed_frames.hpp), --sync-hz included.
#include "datasets/readers/rosbag/rosbag.hpp"

namespace slamfuse::datasets {

/// Stamp from a file name as described above; throws DatasetError naming the file when it has none.
std::int64_t stamp_from_file_name(const std::string& path);

ConvertReport convert_extracted(const RosbagOptions& options, ConvertContext& out);

} // namespace slamfuse::datasets
