#include "algorithms/lidar/frame.hpp"

#include "geometry/se3.hpp"
#include "stream/eigen_pose.hpp"
#include "stream/reader.hpp"

#include <cmath>
#include <stdexcept>

namespace slamfuse::algorithms::lidar {
namespace {

// Unlike geometry::to_stream, Eigen's quaternion of the rotation as it comes, not normalised once more: that
// would move the last bit of some poses (the output stays bit-identical to before the family layout).
stream::Pose to_stream(const Eigen::Isometry3d& T) {
    const Eigen::Quaterniond q(T.linear());
    const Eigen::Vector3d t = T.translation();
    return {{t.x(), t.y(), t.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

class LidarAlgorithm final : public algorithm::Algorithm {
  public:
    LidarAlgorithm(OdometryFactory factory, std::optional<double> correction)
        : factory_(std::move(factory)), correction_param_(correction) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        if (sensors.size() != 1)
            throw std::invalid_argument("the stream describes " + std::to_string(sensors.size()) +
                                        " LiDARs; this method takes exactly one");
        const stream::SensorInfo& lidar = sensors.begin()->second;
        T_body_sensor_ = geometry::from_stream(lidar.T_body_sensor);
        correction_deg_ = vertical_correction_for(lidar, correction_param_);
        odometry_ = factory_(lidar);
    }

    algorithm::Output process(const stream::Record& record) override {
        const Tracked tracked = odometry_->track(read_scan(record, correction_deg_));
        algorithm::Output out;
        if (!tracked.pose) {
            out.events.push_back({stream::EventKind::TrackingLost, tracked.lost_reason});
            lost_ = true;
            return out;
        }
        if (!started_ || tracked.reinitialised)
            out.events.push_back({stream::EventKind::Initialised,
                                  started_ ? "new map after lost frames" : "map started at the first scan"});
        else if (lost_)
            out.events.push_back({stream::EventKind::Relocalised, "tracking against the map again"});
        started_ = true;
        lost_ = false;
        // T_world_body with world = body at the first scan: T_bs * T_s0_sk * T_bs^-1.
        out.pose = to_stream(stream::body_motion(T_body_sensor_, *tracked.pose));
        return out;
    }

  private:
    OdometryFactory factory_;
    std::optional<double> correction_param_; // empty: by the sensor
    double correction_deg_ = 0;
    Eigen::Isometry3d T_body_sensor_ = Eigen::Isometry3d::Identity();
    std::unique_ptr<Odometry> odometry_;
    bool started_ = false, lost_ = false;
};

} // namespace

Scan read_scan(const stream::Record& record, double vertical_correction_deg) {
    const stream::PointCloud cloud = stream::decode<stream::PointCloud>(record);
    Scan scan;
    scan.stamp_s = static_cast<double>(record.header.stamp_ns) * 1e-9;
    scan.points.reserve(cloud.points.size());
    scan.times.reserve(cloud.points.size());
    scan.rings.reserve(cloud.points.size());
    const double tilt = vertical_correction_deg * M_PI / 180;
    for (const stream::Point& p : cloud.points) {
        Eigen::Vector3d x(p.x, p.y, p.z);
        if (!x.allFinite() || !std::isfinite(p.time)) continue;
        if (tilt != 0) {
            // Rotate by `tilt` about the horizontal axis perpendicular to the point's azimuth (z up): the
            // point's elevation grows by `tilt`.
            const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(x);
            if (axis.norm() > 1e-9) x = Eigen::AngleAxisd(tilt, -axis.normalized()) * x;
        }
        scan.points.push_back(x);
        scan.times.push_back(p.time);
        scan.rings.push_back(p.ring);
        if (p.time != 0) scan.has_times = true;
    }
    return scan;
}

double vertical_correction_for(const stream::SensorInfo& lidar, std::optional<double> degrees) {
    if (degrees) return *degrees;
    const auto model = lidar.extra.find("model");
    return model != lidar.extra.end() && model->second == "Velodyne HDL-64E" ? 0.205 : 0.0;
}

std::unique_ptr<algorithm::Algorithm> make_lidar_algorithm(OdometryFactory factory,
                                                           std::optional<double> vertical_correction_deg) {
    return std::make_unique<LidarAlgorithm>(std::move(factory), vertical_correction_deg);
}

} // namespace slamfuse::algorithms::lidar
