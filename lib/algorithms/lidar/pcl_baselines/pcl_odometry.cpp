// gicp and ndt: PCL's Generalized-ICP (Segal et al., RSS 2009) and 3D NDT (Magnusson, 2009) as LiDAR odometry
// baselines. Each scan is range-filtered and subsampled to one point per voxel (edge = max_range / 100, as
// kiss), predicted with a constant velocity and registered by PCL either to a voxel-filtered local map of
// the scans so far (target=map, the default) or to the previous scan alone (target=frame).
// PCL headers stay in this file.
#include "algorithm/registry.hpp"
#include "algorithms/lidar/frame.hpp"
#include "algorithms/lidar/motion_model.hpp"
#include "algorithms/lidar/params.hpp"
#include "algorithms/lidar/preprocess.hpp"
#include "algorithms/lidar/voxel_map.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <pcl/registration/ndt.h>

#include <stdexcept>

namespace slamfuse::algorithms::pcl_baselines {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

struct BaselineConfig {
    std::string method; // "gicp" or "ndt"
    bool to_map = true;
    double max_range = 100.0;
    double min_range = 0.0;
    double voxel() const { return max_range / 100; }
    double ndt_resolution = 2.0;
};

Cloud::Ptr to_pcl(const std::vector<Eigen::Vector3d>& points) {
    Cloud::Ptr cloud(new Cloud);
    cloud->reserve(points.size());
    for (const Eigen::Vector3d& p : points)
        cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
    return cloud;
}

class PclOdometry final : public lidar::Odometry {
  public:
    explicit PclOdometry(BaselineConfig config)
        : config_(std::move(config)), map_(config_.voxel(), config_.max_range, 1) {
        if (config_.method == "gicp") {
            auto gicp =
                std::make_unique<pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>>();
            gicp->setMaxCorrespondenceDistance(3 * config_.voxel());
            gicp->setMaximumIterations(50);
            gicp->setTransformationEpsilon(1e-6);
            registration_ = std::move(gicp);
        } else {
            auto ndt = std::make_unique<pcl::NormalDistributionsTransform<pcl::PointXYZ, pcl::PointXYZ>>();
            ndt->setResolution(float(config_.ndt_resolution));
            ndt->setStepSize(0.1);
            ndt->setTransformationEpsilon(1e-3);
            ndt->setMaximumIterations(35);
            registration_ = std::move(ndt);
        }
    }

    lidar::Tracked track(const lidar::Scan& input) override {
        const lidar::Scan scan = lidar::range_filter(input, config_.min_range, config_.max_range);
        const std::vector<Eigen::Vector3d> points = lidar::voxel_downsample(scan.points, config_.voxel());
        lidar::Tracked out;
        if (points.size() < 30) {
            out.lost_reason =
                std::to_string(points.size()) + " points within range after subsampling: too few";
            return out;
        }
        if (!motion_.started) {
            accept(Eigen::Isometry3d::Identity(), points, scan.stamp_s);
            out.pose = motion_.pose;
            return out;
        }
        const Eigen::Isometry3d prediction = motion_.predict(scan.stamp_s);
        // Frame to frame: register in the previous scan's frame; to the map: in the world frame.
        const Eigen::Isometry3d guess = config_.to_map ? prediction : motion_.pose.inverse() * prediction;
        registration_->setInputSource(to_pcl(points));
        registration_->setInputTarget(target_);
        Cloud aligned;
        registration_->align(aligned, guess.matrix().cast<float>());
        const Eigen::Matrix4d result = registration_->getFinalTransformation().cast<double>();
        if (!registration_->hasConverged() || !result.allFinite()) {
            out.lost_reason = config_.method + " did not converge";
            return out;
        }
        Eigen::Isometry3d estimate(result);
        estimate.linear() = Eigen::Quaterniond(estimate.linear()).normalized().toRotationMatrix();
        if (!config_.to_map) estimate = motion_.pose * estimate;
        accept(estimate, points, scan.stamp_s);
        out.pose = estimate;
        return out;
    }

  private:
    void accept(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& points, double stamp) {
        motion_.accept(pose, stamp);
        if (config_.to_map) {
            map_.update(lidar::transformed(points, pose), pose.translation());
            target_ = to_pcl(map_.points());
        } else {
            target_ = to_pcl(points);
        }
    }

    BaselineConfig config_;
    lidar::VoxelMap map_;
    std::unique_ptr<pcl::Registration<pcl::PointXYZ, pcl::PointXYZ>> registration_;
    Cloud::Ptr target_;
    lidar::MotionModel motion_;
};

using BaselineParams = lidar::LidarParams<BaselineConfig>;
using algorithm::field;

algorithm::AlgorithmInfo describe_baseline(const std::string& method, const std::string& summary) {
    return algorithm::describe<BaselineParams>(
        method, summary, {{stream::SensorKind::Lidar, true, "one LiDAR"}},
        lidar::lidar_table<BaselineConfig>(method,
                                           "metres; also sets the subsampling voxel (max_range / 100)")
            .choice("target", field(&BaselineParams::odometry, &BaselineConfig::to_map),
                    std::vector<std::pair<std::string, bool>>{{"map", true}, {"frame", false}},
                    "map: register to a voxel-filtered local map; frame: to the previous scan"),
        [method](const BaselineParams& p) {
            BaselineConfig config = p.odometry;
            config.method = method;
            return lidar::make_lidar_algorithm(
                [config](const stream::SensorInfo& lidar) {
                    BaselineConfig c = config;
                    c.min_range = std::max(c.min_range, lidar.min_range);
                    return std::make_unique<PclOdometry>(c);
                },
                p.vertical_correction);
        });
}

SLAMFUSE_REGISTER_ALGORITHM(describe_baseline(
    "gicp", "baseline: PCL Generalized-ICP LiDAR odometry, scan to local map (or to the previous scan)"));
SLAMFUSE_REGISTER_ALGORITHM(describe_baseline(
    "ndt", "baseline: PCL 3D NDT LiDAR odometry, scan to local map (or to the previous scan)"));

} // namespace
} // namespace slamfuse::algorithms::pcl_baselines
