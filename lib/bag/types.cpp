// Pixel sizes and message types by name: plain code, in both Bag (open.cpp) and the ROS module.
#include "bag/bag.hpp"

namespace slamfuse::bag {

std::uint32_t bytes_per_pixel(Encoding e) {
    switch (e) {
    case Encoding::Mono8:
        return 1;
    case Encoding::Rgb8:
    case Encoding::Bgr8:
        return 3;
    case Encoding::Mono16:
    case Encoding::Depth16:
        return 2;
    case Encoding::Depth32F:
        return 4;
    }
    return 1;
}

bool is_pose_type(const std::string& type) {
    return type == "geometry_msgs/PoseStamped" || type == "geometry_msgs/PoseWithCovarianceStamped" ||
           type == "geometry_msgs/TransformStamped" || type == "nav_msgs/Odometry" ||
           type == "nav_msgs/Path" || type == "tf2_msgs/TFMessage";
}
bool is_cloud_type(const std::string& type) {
    return type == "sensor_msgs/PointCloud2";
}
bool is_image_type(const std::string& type) {
    return type == "sensor_msgs/Image" || type == "sensor_msgs/CompressedImage";
}
bool is_imu_type(const std::string& type) {
    return type == "sensor_msgs/Imu";
}
bool is_camera_info_type(const std::string& type) {
    return type == "sensor_msgs/CameraInfo";
}

} // namespace slamfuse::bag
