#include "stream/format.hpp"

#include <cstdio>

namespace slamfuse::stream {

bool is_known(std::uint32_t type) {
    switch (static_cast<RecordType>(type)) {
    case RecordType::StreamInfo:
    case RecordType::SensorInfo:
    case RecordType::End:
    case RecordType::Image:
    case RecordType::Depth:
    case RecordType::PointCloud:
    case RecordType::Imu:
    case RecordType::GroundTruthPose:
    case RecordType::EstimatedPose:
    case RecordType::Perturbation:
    case RecordType::Timing:
    case RecordType::Event:
    case RecordType::Metric:
    case RecordType::Provenance:
        return true;
    }
    return false;
}

bool is_sensor_data(std::uint32_t type) {
    return type >= 0x0010 && type <= 0x0015;
}

std::string type_name(std::uint32_t type) {
    switch (static_cast<RecordType>(type)) {
    case RecordType::StreamInfo:
        return "stream-info";
    case RecordType::SensorInfo:
        return "sensor-info";
    case RecordType::End:
        return "end";
    case RecordType::Image:
        return "image";
    case RecordType::Depth:
        return "depth";
    case RecordType::PointCloud:
        return "point-cloud";
    case RecordType::Imu:
        return "imu";
    case RecordType::GroundTruthPose:
        return "ground-truth-pose";
    case RecordType::EstimatedPose:
        return "estimated-pose";
    case RecordType::Perturbation:
        return "perturbation";
    case RecordType::Timing:
        return "timing";
    case RecordType::Event:
        return "event";
    case RecordType::Metric:
        return "metric";
    case RecordType::Provenance:
        return "provenance";
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "unknown-0x%04x", static_cast<unsigned>(type));
    return buf;
}

} // namespace slamfuse::stream
