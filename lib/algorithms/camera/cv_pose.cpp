#include "algorithms/camera/cv_pose.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace slamfuse::algorithms::camera {

Eigen::Isometry3d from_cv(const cv::Mat& Rt) {
    Eigen::Matrix4d m;
    cv::cv2eigen(Rt, m);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.matrix().topRows<3>() = m.topRows<3>();
    return T;
}

cv::Mat to_cv(const Eigen::Isometry3d& T) {
    cv::Mat Rt;
    cv::eigen2cv(T.matrix(), Rt);
    return Rt;
}

cv::Matx44f to_cv_float(const Eigen::Isometry3d& T) {
    cv::Matx44f m;
    cv::eigen2cv(Eigen::Matrix4f(T.matrix().cast<float>()), m);
    return m;
}

Eigen::Isometry3d from_rvec_tvec(const cv::Mat& rvec, const cv::Mat& tvec) {
    cv::Mat R;
    cv::Rodrigues(rvec, R);
    Eigen::Matrix3d rotation;
    Eigen::Vector3d translation;
    cv::cv2eigen(R, rotation);
    cv::cv2eigen(tvec, translation);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = rotation;
    T.translation() = translation;
    return T;
}

RvecTvec to_rvec_tvec(const Eigen::Isometry3d& T) {
    cv::Mat R;
    RvecTvec out;
    cv::eigen2cv(Eigen::Matrix3d(T.linear()), R);
    cv::Rodrigues(R, out.rvec);
    cv::eigen2cv(Eigen::Vector3d(T.translation()), out.tvec);
    return out;
}

} // namespace slamfuse::algorithms::camera
