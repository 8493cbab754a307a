// The LeGO-LOAM adapter: upstream's four ROS nodes (RobustFieldAutonomyLab/LeGO-LOAM 896a7a9, BSD-3-Clause)
// on GTSAM 4.2.0, each its own library, run as threads of this process on slamfuse's ROS stand-in
// (images/common/ros-standin) and served over the adapter protocol as the algorithm `lego-loam`.
//
// Lock step, per scan (README.md): process(), through lego::process_scan (lego_nodes.cpp), publishes the
// scan on /velodyne_points and blocks in wait_until_idle() until every node waits again with nothing
// queued. In between, in upstream's code:
//   imageProjection's thread, blocked in ros::spin, runs cloudHandler: the range image, ground and
//     segmentation; /segmented_cloud_info, /outlier_cloud and /segmented_cloud out;
//   featureAssociation's thread, blocked in Rate::sleep (the stand-in's waits for a message, not for 5 ms),
//     runs its loop once the three have come: /laser_odom_to_init out (not for the first scan, on which it
//     initialises), and every second scan the three clouds for mapping;
//   transformFusion's thread (ros::spin) turns the odometry, corrected by the last mapping result, into
//     /integrated_to_init: the pose this adapter answers;
//   mapOptimization's thread (Rate::sleep) maps the scan when the clouds came and 0.3 s of sensor time have
//     passed since it last mapped (upstream's mappingProcessInterval), adds a key pose to ISAM2 after
//     0.3 m of motion, and publishes /aft_mapped_to_init, which transformFusion takes for the next scans.
// The next scan is published only then: no queue holds more than one scan's messages, nothing is dropped,
// each node sees the same messages in the same order whatever the threads' timing, GTSAM runs without TBB
// and the loop closure (off by default, as upstream) runs in mapOptimization's thread after a mapping step
// once a second of sensor time (patches/0004): runs are deterministic.
//
// Parameters (README.md): `sensor` (vlp16, hdl32, hdl64; auto by the stream's beams) picks the constants of
// upstream's utility.h, each of which `n_scan`, `horizon_scan`, `ang_res_y`, `ang_bottom`,
// `ground_scan_ind` overrides; `use_cloud_ring` (rows from the points' rings, upstream's default, else from
// their elevation), `loop_closure` and `final_trajectory`.
// Answers T_world_body = T_body_lidar T_world_lidar T_body_lidar^-1 at the record's stamp, T_world_lidar
// transformFusion's pose in LiDAR axes (world: the first scan's LiDAR frame; identity for the first scan,
// on which LeGO initialises); finish(): mapOptimization's key poses (cloudKeyPoses6D) as the final
// trajectory.
#include "algorithm/registry.hpp"
#include "errors/errors.hpp"
#include "run/adapter.hpp"
#include "stream/eigen_pose.hpp"

#include "lego_nodes.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace slamfuse;

namespace {

enum class Sensor { Auto, Vlp16, Hdl32, Hdl64 };

struct Config {
    Sensor sensor = Sensor::Auto;
    std::optional<double> n_scan, horizon_scan, ang_res_y, ang_bottom, ground_scan_ind;
    bool use_cloud_ring = true;
    bool loop_closure = false;
    bool final_trajectory = true;
};

/// upstream's utility.h: VLP-16 (its values), HDL-32E (its commented block); HDL-64E: the author's values
/// for KITTI in upstream's issue #12 (utility.h at 896a7a9 has none).
lego::NodeParams preset(Sensor sensor) {
    lego::NodeParams p;
    switch (sensor) {
    case Sensor::Hdl32:
        p.N_SCAN = 32, p.Horizon_SCAN = 1800, p.ang_res_y = 41.33 / 31, p.ang_bottom = 30.67,
        p.groundScanInd = 20;
        break;
    case Sensor::Hdl64:
        p.N_SCAN = 64, p.Horizon_SCAN = 1800, p.ang_res_y = 0.427, p.ang_bottom = 24.9, p.groundScanInd = 50;
        break;
    default: // VLP-16
        p.N_SCAN = 16, p.Horizon_SCAN = 1800, p.ang_res_y = 2.0, p.ang_bottom = 15.0 + 0.1,
        p.groundScanInd = 7;
    }
    return p;
}

class LegoLoamAdapter final : public algorithm::Algorithm {
  public:
    explicit LegoLoamAdapter(Config config) : config_(config) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        if (sensors.size() != 1)
            throw std::invalid_argument("exactly one LiDAR is taken; the stream describes " +
                                        std::to_string(sensors.size()));
        const stream::SensorInfo& lidar = sensors.begin()->second;
        Sensor sensor = config_.sensor;
        if (sensor == Sensor::Auto) {
            const std::uint32_t beams = lidar.beams;
            sensor = beams == 16   ? Sensor::Vlp16
                     : beams == 32 ? Sensor::Hdl32
                     : beams == 64 ? Sensor::Hdl64
                                   : Sensor::Auto;
            if (sensor == Sensor::Auto && !config_.n_scan)
                throw std::invalid_argument("the presets are for 16, 32 and 64 beams; the LiDAR has " +
                                            std::to_string(beams) +
                                            " (set --param sensor, or n_scan and the rest)");
        }
        lego::NodeParams params = preset(sensor);
        if (config_.n_scan) params.N_SCAN = static_cast<int>(*config_.n_scan);
        if (config_.horizon_scan) params.Horizon_SCAN = static_cast<int>(*config_.horizon_scan);
        params.ang_res_x = 360.0 / params.Horizon_SCAN; // 0.2 for upstream's 1800 columns
        if (config_.ang_res_y) params.ang_res_y = *config_.ang_res_y;
        if (config_.ang_bottom) params.ang_bottom = *config_.ang_bottom;
        if (config_.ground_scan_ind) params.groundScanInd = static_cast<int>(*config_.ground_scan_ind);
        if (params.groundScanInd >= params.N_SCAN)
            throw std::invalid_argument("ground_scan_ind " + std::to_string(params.groundScanInd) +
                                        " is not below n_scan " + std::to_string(params.N_SCAN));
        params.useCloudRing = config_.use_cloud_ring;
        params.loopClosureEnableFlag = config_.loop_closure;
        n_scan_ = params.N_SCAN;
        T_body_lidar_ = stream::to_isometry(lidar.T_body_sensor);
        lego::start_nodes(params);
    }

    algorithm::Output process(const stream::Record& record) override {
        const auto cloud = stream::decode<stream::PointCloud>(record);
        std::vector<lego::ScanPoint> scan;
        scan.reserve(cloud.points.size());
        // imageProjection's rows count from the lowest beam; a stream whose ring 0 is the uppermost (KITTI's
        // file order) is turned over, judged by the rings' mean elevations in this scan.
        std::uint16_t top_ring = 0;
        for (const stream::Point& p : cloud.points)
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
                scan.push_back({p.x, p.y, p.z, p.intensity, p.ring});
                top_ring = std::max(top_ring, p.ring);
            }
        if (scan.empty()) // imageProjection reads the first and the last point unchecked
            throw std::invalid_argument("an empty scan (LeGO-LOAM's imageProjection would read past it)");
        if (config_.use_cloud_ring && ring_zero_on_top(scan, top_ring)) {
            std::size_t kept =
                0; // row n_scan - 1 - ring; a ring beyond n_scan rows has none (upstream drops it)
            for (const lego::ScanPoint& p : scan)
                if (p.ring < n_scan_) {
                    scan[kept] = p;
                    scan[kept++].ring = static_cast<std::uint16_t>(n_scan_ - 1 - p.ring);
                }
            scan.resize(kept);
            if (scan.empty()) throw std::invalid_argument("a scan with no point on the n_scan rows");
        }
        const std::int64_t stamp = record.header.stamp_ns;
        frames_[stamp] = record.header.frame_id;
        std::optional<Eigen::Isometry3d> T_world_lidar = lego::process_scan(scan, stamp);
        if (!T_world_lidar && first_) T_world_lidar = Eigen::Isometry3d::Identity(); // LeGO's origin
        first_ = false;
        if (!T_world_lidar) return {};
        return {stream::to_pose(stream::body_motion(T_body_lidar_, *T_world_lidar)), {}};
    }

    std::vector<algorithm::FinalPose> finish() override {
        std::vector<algorithm::FinalPose> poses;
        if (!config_.final_trajectory || first_) return poses; // off, or no scan came
        for (const lego::KeyPose& key : lego::key_poses()) {
            // the key pose's time is its scan's stamp through toSec(): the nearest frame within 1 us
            const auto stamp = static_cast<std::int64_t>(std::llround(key.stamp_s * 1e9));
            auto frame = frames_.lower_bound(stamp - 1000);
            if (frame == frames_.end() || frame->first > stamp + 1000) continue;
            poses.push_back({frame->second, frame->first,
                             stream::to_pose(stream::body_motion(T_body_lidar_, key.T_world_lidar))});
        }
        return poses;
    }

  private:
    /// Whether ring 0 points higher than the top ring (mean elevation of their points).
    static bool ring_zero_on_top(const std::vector<lego::ScanPoint>& scan, std::uint16_t top_ring) {
        double sum[2] = {0, 0};
        std::size_t count[2] = {0, 0};
        for (const lego::ScanPoint& p : scan) {
            const int which = p.ring == 0 ? 0 : p.ring == top_ring ? 1 : -1;
            if (which < 0) continue;
            sum[which] += std::atan2(p.z, std::hypot(p.x, p.y));
            ++count[which];
        }
        return top_ring > 0 && count[0] > 0 && count[1] > 0 && sum[0] / count[0] > sum[1] / count[1];
    }

    Config config_;
    int n_scan_ = 16;
    Eigen::Isometry3d T_body_lidar_ = Eigen::Isometry3d::Identity();
    std::map<std::int64_t, std::uint64_t> frames_; // stamp -> frame id, for the final trajectory
    bool first_ = true;
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<Config>(
    "lego-loam",
    "LeGO-LOAM itself (RobustFieldAutonomyLab/LeGO-LOAM 896a7a9 on GTSAM 4.2.0, its four ROS nodes in their "
    "own image)",
    {{stream::SensorKind::Lidar, true,
      "one LiDAR, points with their rings (16, 32 or 64 beams, or set n_scan)"}},
    algorithm::ParamTable<Config>()
        .choice<Sensor>("sensor", &Config::sensor,
                        {{"auto", Sensor::Auto},
                         {"vlp16", Sensor::Vlp16},
                         {"hdl32", Sensor::Hdl32},
                         {"hdl64", Sensor::Hdl64}},
                        "upstream's sensor constants: VLP-16, HDL-32E, HDL-64E (KITTI); auto: by the beams")
        .number_or_auto("n_scan", &Config::n_scan, algorithm::between(2, 256),
                        "N_SCAN, rows of the range image; auto: the sensor's beams")
        .number_or_auto("horizon_scan", &Config::horizon_scan, algorithm::between(16, 10000),
                        "Horizon_SCAN, columns of the range image (ang_res_x = 360 / it); auto: 1800")
        .number_or_auto("ang_res_y", &Config::ang_res_y, algorithm::above(0),
                        "degrees between rows; auto: 2 (VLP-16), 41.33/31 (HDL-32E), 0.427 (HDL-64E)")
        .number_or_auto("ang_bottom", &Config::ang_bottom, algorithm::at_least(0),
                        "degrees, the lowest row below the horizon; auto: 15.1, 30.67, 24.9")
        .number_or_auto("ground_scan_ind", &Config::ground_scan_ind, algorithm::between(1, 255),
                        "groundScanInd, rows searched for ground from the lowest; auto: 7, 20, 50")
        .flag("use_cloud_ring", &Config::use_cloud_ring,
              "rows from the points' rings (upstream's default), else from their elevation")
        .flag("loop_closure", &Config::loop_closure,
              "upstream's ICP loop closure (off in upstream's utility.h), once a second of sensor time")
        .flag("final_trajectory", &Config::final_trajectory,
              "after the last scan, mapOptimization's key poses as the final trajectory (false: none, so "
              "slam-eval evaluates the per-scan poses)")
        .check([](const Config& c) {
            for (const auto& v : {c.n_scan, c.horizon_scan, c.ground_scan_ind})
                if (v && *v != std::floor(*v))
                    throw UsageError("lego-loam: n_scan, horizon_scan and ground_scan_ind are whole numbers");
        }),
    [](const Config& c) { return std::make_unique<LegoLoamAdapter>(c); }));

} // namespace

int main(int argc, char** argv) {
    const int code = run::adapter_main("lego-loam-adapter", argc, argv);
    // The node threads never end: leave without running static destructors under them. The protocol's
    // records are written.
    std::fflush(nullptr);
    std::_Exit(code);
}
