#include "sample_bag.hpp"

#include "bag_writer.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <opencv2/imgcodecs.hpp>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace slamfuse::test {

namespace {

geometry_msgs::Pose pose(int j) {
    geometry_msgs::Pose p;
    p.position.x = 0.1 * j;
    p.position.y = 2;
    p.position.z = -0.5 * j;
    p.orientation.z = std::sin(0.05 * j);
    p.orientation.w = std::cos(0.05 * j);
    return p;
}

} // namespace

void write_sample_bag(const std::string& path, bool lz4) {
    using F = sensor_msgs::PointField;
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    if (lz4) bag.setCompression(rosbag::compression::LZ4);
    for (int k = 0; k < kScans; ++k) {
        const ros::Time stamp = ros_time(kBagT0 + k * 100'000'000LL);
        sensor_msgs::PointCloud2 c = ouster_cloud(kBagT0 + k * 100'000'000LL, 1, 6, "os_sensor");
        for (int i = 0; i < 4; ++i)
            set_point(c, std::size_t(i),
                      {float(k + 0.25 * i), float(-i), 0.5f, float(10 * i), std::uint32_t(i * 1'000'000), 999,
                       std::uint16_t(i)});
        const float nan = std::numeric_limits<float>::quiet_NaN();
        set_point(c, 4, {nan, nan, nan, 0, 0, 0, 0});
        bag.write("/os_cloud_node/points", stamp, c);

        if (k < 2) {
            sensor_msgs::PointCloud2 v;
            v.header.stamp = stamp;
            v.height = 2;
            v.width = 1;
            v.fields = {point_field("x", 0, F::FLOAT32),    point_field("y", 4, F::FLOAT32),
                        point_field("z", 8, F::FLOAT32),    point_field("intensity", 12, F::FLOAT32),
                        point_field("ring", 16, F::UINT16), point_field("time", 18, F::FLOAT32)};
            v.point_step = 22;
            v.row_step = 22;
            v.data.assign(44, 0);
            for (int i = 0; i < 2; ++i) {
                const std::size_t o = std::size_t(i) * 22;
                put(v.data, o + 0, float(1 + i));
                put(v.data, o + 4, float(2 * k));
                put(v.data, o + 8, -1.0f);
                put(v.data, o + 12, float(i + 0.5));
                put(v.data, o + 16, std::uint16_t(15 - i));
                put(v.data, o + 18, float(-0.01 * i));
            }
            bag.write("/velodyne_points", stamp, v);
        }

        const ros::Time istamp = ros_time(kBagT0 + k * 100'000'000LL + 10'000'000LL);
        sensor_msgs::Image im = mono8_image(kBagT0 + k * 100'000'000LL + 10'000'000LL, 4, 3, 6);
        cv::Mat mat(3, 4, CV_8UC1);
        for (int r = 0; r < 3; ++r)
            for (int col = 0; col < 4; ++col) {
                im.data[std::size_t(r * 6 + col)] = std::uint8_t(10 * k + 4 * r + col);
                mat.at<std::uint8_t>(r, col) = std::uint8_t(10 * k + 4 * r + col);
            }
        bag.write("/camera/image_raw", istamp, im);

        sensor_msgs::Image rgb;
        rgb.header.stamp = istamp;
        rgb.width = 2;
        rgb.height = 1;
        rgb.encoding = "rgb8";
        rgb.step = 6;
        rgb.data = {0, 100, std::uint8_t(200 + k), 1, 101, std::uint8_t(200 + k)};
        bag.write("/camera/rgb", istamp, rgb);

        sensor_msgs::Image d = rgb;
        d.encoding = "16UC1";
        d.step = 4;
        d.data.assign(4, 0);
        put(d.data, 0, std::uint16_t(1000 + k));
        put(d.data, 2, std::uint16_t(1001 + k));
        bag.write("/camera/depth", istamp, d);

        sensor_msgs::Image d32 = rgb;
        d32.encoding = "32FC1";
        d32.step = 8;
        d32.data.assign(8, 0);
        put(d32.data, 0, 0.5f);
        put(d32.data, 4, 1.5f);
        bag.write("/camera/depth32", istamp, d32);

        sensor_msgs::CompressedImage ci;
        ci.header.stamp = istamp;
        ci.format = "png";
        cv::imencode(".png", mat, ci.data);
        bag.write("/camera/compressed", istamp, ci);
    }
    const std::int64_t start = kBagT0 - 50'000'000LL;
    for (int j = 0; j < kImuSamples; ++j) {
        const sensor_msgs::Imu m =
            imu_message(start + j * 10'000'000LL, {0.01 * j, -0.02, 0.03}, {0.1, 0.2, 9.81 + 0.001 * j});
        bag.write("/imu/data", m.header.stamp, m);
    }
    nav_msgs::Path path_msg;
    for (int j = 0; j < kPoses; ++j) {
        const ros::Time stamp = ros_time(start + j * 50'000'000LL);
        geometry_msgs::PoseStamped p;
        p.header.stamp = stamp;
        p.header.frame_id = "world";
        p.pose = pose(j);
        bag.write("/ground_truth", stamp, p);
        nav_msgs::Odometry o;
        o.header = p.header;
        o.child_frame_id = "base_link";
        o.pose.pose = p.pose;
        bag.write("/odom", stamp, o);
        geometry_msgs::PoseWithCovarianceStamped pc;
        pc.header = p.header;
        pc.pose.pose = p.pose;
        bag.write("/pose_cov", stamp, pc);
        geometry_msgs::TransformStamped tr;
        tr.header = p.header;
        tr.child_frame_id = "sensor";
        tr.transform.translation.x = p.pose.position.x;
        tr.transform.translation.y = p.pose.position.y;
        tr.transform.translation.z = p.pose.position.z;
        tr.transform.rotation = p.pose.orientation;
        bag.write("/transform", stamp, tr);
        tf2_msgs::TFMessage tf;
        tr.header.frame_id = "odom";
        tr.child_frame_id = "base_link";
        tf.transforms.push_back(tr);
        geometry_msgs::TransformStamped cam;
        cam.header.stamp = stamp;
        cam.header.frame_id = "base_link";
        cam.child_frame_id = "camera";
        cam.transform.translation.z = 1;
        cam.transform.rotation.w = 1;
        tf.transforms.push_back(cam);
        bag.write("/tf", stamp, tf);
        if (j < 3) path_msg.poses.push_back(p);
        if (j == 1 || j == 2) {
            path_msg.header.stamp = stamp;
            bag.write("/path", stamp, path_msg);
        }
    }
    bag.close();
}

namespace {

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child,
                                          const std::array<double, 3>& t, const std::array<double, 4>& q) {
    geometry_msgs::TransformStamped tr;
    tr.header.stamp = ros_time(kBagT0);
    tr.header.frame_id = parent;
    tr.child_frame_id = child;
    tr.transform.translation.x = t[0];
    tr.transform.translation.y = t[1];
    tr.transform.translation.z = t[2];
    tr.transform.rotation.x = q[0];
    tr.transform.rotation.y = q[1];
    tr.transform.rotation.z = q[2];
    tr.transform.rotation.w = q[3];
    return tr;
}

sensor_msgs::CameraInfo camera_info(std::int64_t stamp, std::uint32_t width, std::uint32_t height) {
    sensor_msgs::CameraInfo c;
    c.header.stamp = ros_time(stamp);
    c.header.frame_id = "camera_optical";
    c.width = width;
    c.height = height;
    c.distortion_model = "plumb_bob";
    c.D = {-0.1, 0.01, 0.001, -0.002, 0.0005};
    c.K = {100, 0, 2, 0, 101, 1.5, 0, 0, 1};
    c.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    c.P = {98, 0, 2.5, 0, 0, 98, 1.25, 0, 0, 0, 1, 0};
    return c;
}

} // namespace

void write_calibrated_bag(const std::string& path) {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    tf2_msgs::TFMessage tf; // one latched message with every static transform, as a recorder writes it
    const double h = std::sqrt(0.5);
    tf.transforms = {transform("base_link", "os_sensor", {0.1, 0, 0.3}, {0, 0, h, h}),
                     transform("base_link", "camera_link", {0.2, 0.05, 0.1}, {0, 0, 0, 1}),
                     transform("camera_link", "camera_optical", {0, 0, 0}, {-0.5, 0.5, -0.5, 0.5}),
                     transform("base_link", "imu_link", {0, 0, 0.05}, {1, 0, 0, 0}),
                     transform("map", "odom", {5, 0, 0}, {0, 0, 0, 1})};
    bag.write("/tf_static", ros_time(kBagT0), tf);
    for (int k = 0; k < kCalibratedScans; ++k) {
        const std::int64_t stamp = kBagT0 + k * 100'000'000LL;
        sensor_msgs::PointCloud2 c = ouster_cloud(stamp, 1, 1, "os_sensor");
        set_point(c, 0, {1.0f + float(k), 0, 0, 1, 0, 0, 0});
        bag.write("/os_cloud_node/points", c.header.stamp, c);
        sensor_msgs::Image im = mono8_image(stamp + 10'000'000LL, 4, 3, 4, "camera_optical");
        bag.write("/camera/image_raw", im.header.stamp, im);
        bag.write("/camera/image_rect", im.header.stamp, im);
        bag.write("/camera/camera_info", im.header.stamp, camera_info(stamp + 10'000'000LL, 4, 3));
        bag.write("/camera/wrong_info", im.header.stamp, camera_info(stamp + 10'000'000LL, 8, 6));
        const sensor_msgs::Imu m = imu_message(stamp, {0, 0, 0}, {0, 0, 9.81}, "/imu_link");
        bag.write("/imu/data", m.header.stamp, m);
        nav_msgs::Odometry g; // ground truth of the LiDAR's frame: at (k, 2, 0), unrotated, in map
        g.header.stamp = ros_time(stamp);
        g.header.frame_id = "map";
        g.child_frame_id = "/os_sensor";
        g.pose.pose.position.x = k;
        g.pose.pose.position.y = 2;
        g.pose.pose.orientation.w = 1;
        bag.write("/ground_truth/os_sensor", g.header.stamp, g);
        g.child_frame_id = "elsewhere"; // a frame /tf_static does not know
        bag.write("/ground_truth/elsewhere", g.header.stamp, g);
    }
    bag.close();
}

void write_subt_bag(const std::string& path) {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    for (int k = 0; k < kCalibratedScans; ++k) {
        const std::int64_t stamp = kBagT0 + k * 100'000'000LL;
        sensor_msgs::PointCloud2 c = ouster_cloud(stamp, 1, 1, "sherman/ouster");
        set_point(c, 0, {2.0f + float(k), 0, 0, 1, 0, 0, 0});
        bag.write("/sherman/lidar_points", c.header.stamp, c);
        const sensor_msgs::Image im = mono8_image(stamp + 10'000'000LL, 4, 3, 4, "sherman/multisense/left");
        bag.write("/sherman/multisense/left/image_rect_color", im.header.stamp, im);
        const sensor_msgs::Imu m = imu_message(stamp, {0, 0, 0}, {0, 0, 9.81}, "sherman/imu");
        bag.write("/sherman/imu/data", m.header.stamp, m);
        nav_msgs::Odometry o;
        o.header.stamp = ros_time(stamp);
        o.header.frame_id = "sherman/odom";
        o.pose.pose.orientation.w = 1;
        bag.write("/sherman/odom", o.header.stamp, o);
    }
    bag.close();
}

} // namespace slamfuse::test
