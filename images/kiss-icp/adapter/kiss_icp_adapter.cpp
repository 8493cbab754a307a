// The KISS-ICP adapter: upstream's C++ pipeline (PRBonn/kiss-icp 4bd9a10, cpp/kiss_icp, MIT) served over
// slamfuse's adapter protocol as the algorithm `kiss-icp`. Upstream's code is built as it is; this file
// does what upstream's Python front end does around it (python/kiss_icp/):
// - the config: KISSConfig's fields and defaults, the voxel size max_range / 100 when not given
//   (config/config.py);
// - KITTI (datasets/kitti_raw.py, kitti.py): each point tilted up by 0.205 degrees about p x z (upstream's
//   _correct_kitti_scan in pybind/kiss_icp_pybind.cpp); on raw sequences the per-point times
//   0.5 (-atan2(y, x) / pi + 1) from the corrected points; on odometry sequences no times (no deskew);
// - elsewhere the stream's per-point times, or none (no deskew) when the stream has none.
// Frames: upstream's pose() is T_world_lidar with the world its first scan's LiDAR frame; slamfuse wants
// T_world_body at the record's stamp with the world the body frame at the first scan:
//   T_wb = T_bl T_wl T_bl^-1.
// When: deskewing moves every point to the time of the latest one (normalised time s = 1), so upstream's
// pose describes the end of the sweep. With pose_time=stamp (the default) the adapter moves it back to the
// record's stamp along upstream's own constant velocity over the sweep, as its deskew does:
//   T_wl(stamp) = T_wl(end) exp((s_stamp - 1) log(delta)),  s_stamp = (0 - t_min) / (t_max - t_min)
// with delta upstream's last scan-to-scan motion and t the stream's per-point times (seconds from the stamp).
#include "algorithm/registry.hpp"
#include "run/adapter.hpp"
#include "stream/eigen_pose.hpp"

#include <kiss_icp/pipeline/KissICP.hpp>

#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

using namespace slamfuse;

namespace {

enum class Kitti { Auto, Raw, Odometry, Off };
enum class PoseTime { Stamp, End };

struct Config {
    kiss_icp::pipeline::KISSConfig kiss;
    std::optional<double> voxel_size; // empty: max_range / 100, as upstream's Python config
    Kitti kitti = Kitti::Auto;        // auto: as upstream's KITTI loaders when the stream is KITTI
    PoseTime pose_time = PoseTime::Stamp;
};

/// KITTI's HDL-64E reports elevations about 0.205 degrees too low (upstream's _correct_kitti_scan).
Eigen::Vector3d correct_kitti(const Eigen::Vector3d& p) {
    constexpr double kOffset = 0.205 * M_PI / 180.0;
    const Eigen::Vector3d axis = p.cross(Eigen::Vector3d::UnitZ());
    return Eigen::AngleAxisd(kOffset, axis.normalized()) * p;
}

class KissIcpAdapter final : public algorithm::Algorithm {
  public:
    explicit KissIcpAdapter(Config config) : config_(std::move(config)) {
        if (!config_.voxel_size)
            config_.kiss.voxel_size = config_.kiss.max_range / 100.0;
        else
            config_.kiss.voxel_size = *config_.voxel_size;
    }

    void set_source(const stream::StreamInfo& source) override {
        if (config_.kitti != Kitti::Auto) return;
        config_.kitti = Kitti::Off;
        if (source.dataset != "kitti") return;
        const auto layout = source.extra.find("layout");
        config_.kitti =
            layout != source.extra.end() && layout->second == "odometry" ? Kitti::Odometry : Kitti::Raw;
    }

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        if (sensors.size() != 1)
            throw std::invalid_argument("kiss-icp takes exactly one LiDAR; the stream describes " +
                                        std::to_string(sensors.size()));
        T_body_lidar_ = stream::to_isometry(sensors.begin()->second.T_body_sensor);
        pipeline_ = std::make_unique<kiss_icp::pipeline::KissICP>(config_.kiss);
    }

    algorithm::Output process(const stream::Record& record) override {
        const auto cloud = stream::decode<stream::PointCloud>(record);
        std::vector<Eigen::Vector3d> points;
        std::vector<double> stream_times, times;
        points.reserve(cloud.points.size());
        stream_times.reserve(cloud.points.size());
        // The stream's per-point times (s from the stamp); all equal (all 0: the stream has none): unused.
        double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
        for (const stream::Point& p : cloud.points) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
            Eigen::Vector3d point(p.x, p.y, p.z);
            if (config_.kitti != Kitti::Off) point = correct_kitti(point);
            points.push_back(point);
            stream_times.push_back(p.time);
            t_min = std::min<double>(t_min, p.time), t_max = std::max<double>(t_max, p.time);
        }
        if (config_.kitti == Kitti::Raw) {
            times.reserve(points.size());
            for (const Eigen::Vector3d& p : points)
                times.push_back(0.5 * (-std::atan2(p.y(), p.x()) / M_PI + 1.0));
        } else if (config_.kitti == Kitti::Off && t_max > t_min) {
            times = std::move(stream_times);
        }
        pipeline_->RegisterFrame(points, times);
        Sophus::SE3d T_wl = pipeline_->pose();
        const bool deskewed = config_.kiss.deskew && !times.empty();
        if (deskewed && config_.pose_time == PoseTime::Stamp && t_max > t_min) {
            const double s_stamp = (0.0 - t_min) / (t_max - t_min);
            T_wl = T_wl * Sophus::SE3d::exp((s_stamp - 1.0) * pipeline_->delta().log());
        }
        Eigen::Isometry3d T(T_wl.matrix());
        return {stream::to_pose(stream::body_motion(T_body_lidar_, T)), {}};
    }

  private:
    Config config_;
    Eigen::Isometry3d T_body_lidar_ = Eigen::Isometry3d::Identity();
    std::unique_ptr<kiss_icp::pipeline::KissICP> pipeline_;
};

using algorithm::field;
using kiss_icp::pipeline::KISSConfig;

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<Config>(
    "kiss-icp", "KISS-ICP itself (PRBonn/kiss-icp 4bd9a10, upstream's C++ pipeline in its own image)",
    {{stream::SensorKind::Lidar, true, "one LiDAR, points in its own frame"}},
    algorithm::ParamTable<Config>()
        .number_or_auto("voxel_size", &Config::voxel_size, algorithm::above(0),
                        "metres; auto: max_range / 100 (upstream's Python config)")
        .number("max_range", field(&Config::kiss, &KISSConfig::max_range), algorithm::above(0), "metres")
        .number("min_range", field(&Config::kiss, &KISSConfig::min_range), algorithm::at_least(0), "metres")
        .integer("max_points_per_voxel", field(&Config::kiss, &KISSConfig::max_points_per_voxel),
                 algorithm::between(1, 1000), "points kept in each voxel of the local map")
        .number("min_motion_th", field(&Config::kiss, &KISSConfig::min_motion_th), algorithm::at_least(0),
                "metres; slower scans do not update the adaptive threshold")
        .number("initial_threshold", field(&Config::kiss, &KISSConfig::initial_threshold),
                algorithm::above(0), "metres, before any model deviation is known")
        .integer("max_num_iterations", field(&Config::kiss, &KISSConfig::max_num_iterations),
                 algorithm::between(1, 100000), "ICP iterations at most")
        .number("convergence_criterion", field(&Config::kiss, &KISSConfig::convergence_criterion),
                algorithm::above(0), "ICP stops when the update's norm is below it")
        .integer("max_num_threads", field(&Config::kiss, &KISSConfig::max_num_threads),
                 algorithm::between(0, 1024), "TBB threads; 0: all cores; 1: bit-reproducible runs")
        .flag("deskew", field(&Config::kiss, &KISSConfig::deskew), "motion compensation with per-point times")
        .choice<Kitti>(
            "kitti", &Config::kitti,
            {{"auto", Kitti::Auto}, {"raw", Kitti::Raw}, {"odometry", Kitti::Odometry}, {"off", Kitti::Off}},
            "upstream's KITTI handling; auto: raw or odometry as the stream says, off elsewhere")
        .choice<PoseTime>("pose_time", &Config::pose_time,
                          {{"stamp", PoseTime::Stamp}, {"end", PoseTime::End}},
                          "stamp: the pose at the record's stamp; end: upstream's own, at the sweep's end"),
    [](const Config& c) { return std::make_unique<KissIcpAdapter>(c); }));

} // namespace

int main(int argc, char** argv) {
    return run::adapter_main("kiss-icp-adapter", argc, argv);
}
