#pragma once
// What the LOAM family's adapters share (images/floam, images/aloam): the one LiDAR they take, its scan
// lines as LOAM's scan registration knows them, and a slamfuse scan as PCL's cloud.
#include "stream/records.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace loam_scan {

/// The stream's one LiDAR; `system` names the algorithm in the refusal.
inline const slamfuse::stream::SensorInfo&
the_lidar(const std::map<std::uint16_t, slamfuse::stream::SensorInfo>& sensors, const std::string& system) {
    if (sensors.size() != 1)
        throw std::invalid_argument(system + " takes exactly one LiDAR; the stream describes " +
                                    std::to_string(sensors.size()));
    return sensors.begin()->second;
}

/// `scan_line` if set, else the LiDAR's beams; 16, 32 or 64 (the only layouts LOAM's scan registration
/// knows), else a refusal naming `who`.
inline int scan_lines(const slamfuse::stream::SensorInfo& lidar, std::optional<double> scan_line,
                      const std::string& who) {
    const double lines = scan_line.value_or(lidar.beams);
    if (lines != 16 && lines != 32 && lines != 64)
        throw std::invalid_argument(who + " knows 16, 32 and 64 scan lines; " +
                                    std::string(scan_line ? "scan_line is " : "the LiDAR has ") +
                                    std::to_string(static_cast<int>(lines)) + " (set --param scan_line)");
    return static_cast<int>(lines);
}

/// The scan's points in their order, intensity as given.
inline pcl::PointCloud<pcl::PointXYZI> to_pcl(const slamfuse::stream::PointCloud& cloud) {
    pcl::PointCloud<pcl::PointXYZI> scan;
    scan.reserve(cloud.points.size());
    for (const slamfuse::stream::Point& p : cloud.points) {
        pcl::PointXYZI q;
        q.x = p.x, q.y = p.y, q.z = p.z, q.intensity = p.intensity;
        scan.push_back(q);
    }
    return scan;
}

} // namespace loam_scan
