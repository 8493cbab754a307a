#include "algorithms/camera/orb/pose.hpp"

#include "algorithms/camera/cv_pose.hpp"

#include <opencv2/calib3d.hpp>

namespace slamfuse::algorithms::orb {

namespace {

/// Inliers of T_cw: matches that project within threshold_px times their level scale.
PoseEstimate count_inliers(const Eigen::Isometry3d& T_cw, const std::vector<Eigen::Vector3d>& world,
                           const std::vector<Eigen::Vector2d>& pixel, const std::vector<double>& sigma,
                           const Pinhole& camera, double threshold_px) {
    PoseEstimate e{T_cw, std::vector<char>(world.size(), 0), 0};
    if (!T_cw.matrix().allFinite()) return e;
    for (std::size_t i = 0; i < world.size(); ++i) {
        const Eigen::Vector3d pc = T_cw * world[i];
        if (pc.z() <= 0) continue;
        if ((camera.project(pc) - pixel[i]).norm() <= threshold_px * sigma[i]) e.inlier[i] = 1, ++e.inliers;
    }
    return e;
}

} // namespace

std::optional<PoseEstimate> estimate_pose(const std::vector<Eigen::Vector3d>& world,
                                          const std::vector<Eigen::Vector2d>& pixel,
                                          const std::vector<double>& sigma, const Pinhole& camera,
                                          double threshold_px, int min_inliers,
                                          const std::optional<Eigen::Isometry3d>& prior) {
    const int n = static_cast<int>(world.size());
    if (n < std::max(6, min_inliers)) return std::nullopt;
    std::vector<cv::Point3d> object(world.size());
    std::vector<cv::Point2d> image(world.size());
    for (int i = 0; i < n; ++i) {
        object[static_cast<std::size_t>(i)] = {world[static_cast<std::size_t>(i)].x(),
                                               world[static_cast<std::size_t>(i)].y(),
                                               world[static_cast<std::size_t>(i)].z()};
        image[static_cast<std::size_t>(i)] = {pixel[static_cast<std::size_t>(i)].x(),
                                              pixel[static_cast<std::size_t>(i)].y()};
    }
    const cv::Mat K(camera.K());
    std::optional<PoseEstimate> best;
    try {
        cv::Mat rvec, tvec;
        std::vector<int> ransac_inliers;
        if (!cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, false, 200,
                                static_cast<float>(threshold_px), 0.999, ransac_inliers, cv::SOLVEPNP_EPNP) ||
            static_cast<int>(ransac_inliers.size()) < min_inliers)
            return std::nullopt;
        std::vector<cv::Point3d> o;
        std::vector<cv::Point2d> p;
        for (int i : ransac_inliers)
            o.push_back(object[static_cast<std::size_t>(i)]), p.push_back(image[static_cast<std::size_t>(i)]);
        // OpenCV returns the EPnP solution over all of RANSAC's inliers, not the model that found them;
        // over points 0.5-30 m deep, that pose refined by Levenberg-Marquardt at times kept under 10 of
        // about 380 RANSAC inliers. So the refinement also starts from the prior (the predicted pose)
        // when there is one, and the start with more inliers wins.
        std::vector<std::pair<cv::Mat, cv::Mat>> starts{{rvec, tvec}};
        if (prior) {
            camera::RvecTvec start = camera::to_rvec_tvec(*prior);
            starts.emplace_back(start.rvec, start.tvec);
        }
        for (auto& [r, t] : starts) {
            cv::solvePnPRefineLM(o, p, K, cv::noArray(), r, t);
            PoseEstimate e =
                count_inliers(camera::from_rvec_tvec(r, t), world, pixel, sigma, camera, threshold_px);
            if (!best || e.inliers > best->inliers) best = std::move(e);
        }
    } catch (const cv::Exception&) {
        return std::nullopt; // degenerate configuration
    }
    if (!best || best->inliers < min_inliers) return std::nullopt;
    return best;
}

} // namespace slamfuse::algorithms::orb
