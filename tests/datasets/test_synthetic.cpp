// The synthetic generator against its own scene and trajectory, with independent geometry written here:
// LiDAR returns lie on a surface, depth pixels back-project onto one, the IMU reads the trajectory's
// derivatives, and the same seed gives the same records.
#include "datasets/synthetic/generator.hpp"
#include "helpers.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>

using namespace slamfuse;
namespace syn = slamfuse::datasets::synthetic;

namespace {

/// Distance from p to the nearest surface: the ground z = 0, box faces, pole sides and tops.
double surface_distance(const syn::Scene& s, const Eigen::Vector3d& p) {
    double best = std::abs(p.z());
    for (const auto& b : s.boxes) {
        const Eigen::Vector3d lo = b.lo, hi = b.hi;
        const Eigen::Vector3d out = (lo - p).cwiseMax(p - hi).cwiseMax(Eigen::Vector3d::Zero());
        double d = out.norm();
        if (d == 0) { // inside: the nearest face
            d = std::min({p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y(), p.z() - lo.z(),
                          hi.z() - p.z()});
        }
        best = std::min(best, d);
    }
    for (const auto& c : s.poles) {
        const double r = std::hypot(p.x() - c.center.x(), p.y() - c.center.y());
        const double dz = std::max({-p.z(), p.z() - c.height, 0.0});
        const double dr =
            p.z() >= 0 && p.z() <= c.height ? std::abs(r - c.radius) : std::max(r - c.radius, 0.0);
        best = std::min(best, std::hypot(dr, dz));
    }
    return best;
}

Eigen::Isometry3d iso(const stream::Pose& p) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(p.q[3], p.q[0], p.q[1], p.q[2]).toRotationMatrix();
    T.translation() = Eigen::Vector3d(p.t[0], p.t[1], p.t[2]);
    return T;
}

syn::GeneratorConfig small(std::uint64_t seed) {
    syn::GeneratorConfig c;
    c.frames = 4;
    c.seed = seed;
    c.stereo = true;
    c.lidar_config.columns = 360;
    c.lidar_config.beams = 16;
    c.camera.width = 80;
    c.camera.height = 60;
    c.camera.fx = c.camera.fy = 60;
    c.camera.cx = 39.5;
    c.camera.cy = 29.5;
    return c;
}

test::Converted run(const syn::GeneratorConfig& c) {
    return test::convert([&](auto& ctx) { return syn::generate(c, ctx); });
}

} // namespace

TEST_CASE("synthetic: every LiDAR return lies on a scene surface") {
    for (const auto shape : {syn::Shape::Loop, syn::Shape::FigureEight, syn::Shape::Corridor}) {
        CAPTURE(syn::to_string(shape));
        auto cfg = small(7);
        cfg.trajectory.shape = shape;
        cfg.lidar_config.range_noise = 0;
        const auto out = run(cfg);
        REQUIRE(out.complete);
        const auto scene = syn::build_scene(cfg.trajectory, 0.4 + cfg.lidar_config.period, cfg.seed);
        const auto& lidar = out.sensor("lidar");
        CHECK(lidar.beams == 16);
        const Eigen::Isometry3d T_bl = iso(lidar.T_body_sensor);
        const auto clouds = out.of(stream::RecordType::PointCloud, lidar.id);
        const auto gt = out.of(stream::RecordType::GroundTruthPose, out.sensor("groundtruth").id);
        REQUIRE(clouds.size() == 4);
        REQUIRE(gt.size() == 4);
        std::size_t at_stamp = 0, total = 0;
        for (std::size_t f = 0; f < 4; ++f) {
            const auto pts = test::points_of(*clouds[f]);
            CHECK(pts.size() > 360 * 16 / 4); // most beams hit something (ground, walls, objects)
            const Eigen::Isometry3d T_wb = iso(test::pose_of(*gt[f]).pose);
            const double t = (clouds[f]->meta.stamp_ns - 1'000'000'000) * 1e-9;
            for (const auto& p : pts) {
                REQUIRE(p.ring < 16);
                REQUIRE(p.time >= 0);
                REQUIRE(p.time < 0.1);
                const Eigen::Vector3d x(p.x, p.y, p.z);
                // Points of the first column (time 0) through the stream's ground truth alone.
                if (p.time == 0) {
                    REQUIRE(surface_distance(scene, T_wb * T_bl * x) < 2e-3);
                    ++at_stamp;
                }
                // Every point through the trajectory at its own time.
                REQUIRE(surface_distance(scene, syn::pose_at(cfg.trajectory, t + p.time) * T_bl * x) < 2e-3);
                ++total;
            }
        }
        CHECK(at_stamp > 20);
        CHECK(total > 4000);
    }
}

namespace {

/// Back-projects every valid depth pixel of the run of `cfg` and requires it on a scene surface; returns how
/// many there were.
std::size_t depth_on_surfaces(const syn::GeneratorConfig& cfg, const test::Converted& out) {
    const auto scene = syn::build_scene(cfg.trajectory, 0.5, cfg.seed);
    const auto& depth = out.sensor("depth");
    CHECK(depth.depth_scale == 1000);
    const Eigen::Isometry3d T_bc = iso(depth.T_body_sensor);
    const auto [fx, fy, cx, cy] = depth.intrinsics;
    const auto frames = out.of(stream::RecordType::Depth, depth.id);
    const auto gt = out.of(stream::RecordType::GroundTruthPose, out.sensor("groundtruth").id);
    REQUIRE(frames.size() == cfg.frames);
    std::size_t valid = 0;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const auto img = test::image_of(*frames[f]);
        REQUIRE(img.width == cfg.camera.width);
        const Eigen::Isometry3d T_wc = iso(test::pose_of(*gt[f]).pose) * T_bc;
        for (std::uint32_t v = 0; v < img.height; ++v)
            for (std::uint32_t u = 0; u < img.width; ++u) {
                const std::uint16_t raw =
                    reinterpret_cast<const std::uint16_t*>(img.data + v * img.stride)[u];
                if (raw == 0) continue;
                const double z = raw / 1000.0;
                const Eigen::Vector3d X((u - cx) / fx * z, (v - cy) / fy * z, z);
                // Quantisation: half a millimetre in z, stretched along the ray.
                REQUIRE(surface_distance(scene, T_wc * X) < 1.5e-3);
                ++valid;
            }
    }
    return valid;
}

} // namespace

TEST_CASE("synthetic: depth pixels back-project onto scene surfaces, colour and stereo images are textured") {
    const auto cfg = small(3);
    const auto out = run(cfg);
    CHECK(depth_on_surfaces(cfg, out) > 4 * 80 * 60 / 3);
    for (const char* name : {"rgb", "left", "right"}) {
        const auto imgs = out.of(stream::RecordType::Image, out.sensor(name).id);
        REQUIRE(imgs.size() == 4);
        const auto img = test::image_of(*imgs[2]);
        std::uint8_t lo = 255, hi = 0;
        for (std::size_t i = 0; i < img.data_size(); ++i)
            lo = std::min(lo, img.data[i]), hi = std::max(hi, img.data[i]);
        CHECK(hi - lo > 80);
    }
    // The stereo pair sees the same scene from 0.3 m apart: the images differ.
    const auto l = test::image_of(*out.of(stream::RecordType::Image, out.sensor("left").id)[0]);
    const auto r = test::image_of(*out.of(stream::RecordType::Image, out.sensor("right").id)[0]);
    CHECK(std::memcmp(l.data, r.data, l.data_size()) != 0);
}

TEST_CASE("synthetic: --camera-yaw turns the cameras and the stereo baseline about the body's z axis") {
    auto cfg = small(3);
    cfg.camera_yaw_deg = 90; // looking left: optical x (right) = body forward, y (down) = -z, z = body left
    const auto out = run(cfg);
    const Eigen::Isometry3d T_bc = iso(out.sensor("depth").T_body_sensor);
    Eigen::Matrix3d expected;
    expected << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    CHECK((T_bc.linear() - expected).norm() < 1e-9);
    CHECK((T_bc.translation() - Eigen::Vector3d(0.3, 0, 0.5)).norm() < 1e-9);
    // The pair 0.3 m apart along the camera's x axis, now the body's x: left 0.15 m behind the camera centre.
    CHECK((iso(out.sensor("left").T_body_sensor).translation() - Eigen::Vector3d(0.15, 0, 0.5)).norm() <
          1e-9);
    CHECK((iso(out.sensor("right").T_body_sensor).translation() - Eigen::Vector3d(0.45, 0, 0.5)).norm() <
          1e-9);
    CHECK(depth_on_surfaces(cfg, out) > 4 * 80 * 60 / 3);
}

TEST_CASE("synthetic: a camera pixel is the mean of 2x2 rays over it, its depth the ray through its centre") {
    // Looking straight down from 1 m onto the bare ground (no boxes, no poles), with a wide pixel (1/8 m
    // at 1 m, the texture cells are 0.25 m): each sub-pixel ray meets z = 0 at o + 1 m * R ray, by hand.
    const syn::Scene bare;
    syn::CameraConfig c;
    c.width = 16, c.height = 12, c.fx = c.fy = 8, c.cx = 7.5, c.cy = 5.5;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1; // optical x = world x, y = -y, z = down
    T.translation() = Eigen::Vector3d(0.37, 0.91, 1.0);
    std::vector<std::uint8_t> gray;
    std::vector<std::uint16_t> depth;
    syn::render_camera(bare, c, T, nullptr, &gray, &depth);
    int averaged = 0; // pixels whose value is not the texture at their centre
    for (std::uint32_t v = 0; v < c.height; ++v)
        for (std::uint32_t u = 0; u < c.width; ++u) {
            const auto ground = [&](double x, double y) {
                const Eigen::Vector3d p = T * Eigen::Vector3d((x - c.cx) / c.fx, (y - c.cy) / c.fy, 1.0);
                return syn::camera_texture(p, 0);
            };
            float sum = 0;
            for (double dy : {-0.25, 0.25})
                for (double dx : {-0.25, 0.25})
                    sum += ground(u + dx, v + dy);
            const int expected = static_cast<int>(std::lround(255.0f * sum / 4));
            const std::size_t k = v * c.width + u;
            CHECK(std::abs(gray[k] - expected) <= 1);
            CHECK(depth[k] == 1000); // z = 1 m along the optical axis, in mm
            averaged += std::abs(gray[k] - static_cast<int>(std::lround(255.0f * ground(u, v)))) > 1;
        }
    CHECK(averaged > 10);
}

TEST_CASE("synthetic: the IMU reads the trajectory's derivatives") {
    // Loop of radius R at speed v, counter-clockwise: yaw rate v / R, centripetal acceleration v^2 / R to
    // the left (+y of the body), gravity reaction +9.81 on z, nothing forward.
    syn::TrajectoryConfig loop;
    loop.speed = 5;
    loop.size = 20;
    syn::ImuConfig imu;
    for (double t : {0.0, 1.3, 7.7}) {
        const auto m = syn::ImuModel::ideal(loop, imu, t);
        CHECK(m.gyro[2] == doctest::Approx(5.0 / 20));
        CHECK(m.accel[0] == doctest::Approx(0).scale(1));
        CHECK(m.accel[1] == doctest::Approx(25.0 / 20));
        CHECK(m.accel[2] == doctest::Approx(9.81));
    }
    // Figure eight and corridor: velocity is the derivative of position (central differences).
    for (const auto shape : {syn::Shape::FigureEight, syn::Shape::Corridor}) {
        syn::TrajectoryConfig c;
        c.shape = shape;
        const double h = 1e-5;
        for (double t : {0.4, 3.0, 11.0}) {
            const auto s = syn::state_at(c, t);
            const Eigen::Vector3d v = (syn::state_at(c, t + h).p - syn::state_at(c, t - h).p) / (2 * h);
            const Eigen::Vector3d a = (syn::state_at(c, t + h).v - syn::state_at(c, t - h).v) / (2 * h);
            CHECK((v - s.v).norm() < 1e-5);
            CHECK((a - s.a).norm() < 1e-4);
            const double yaw_rate = (syn::state_at(c, t + h).yaw - syn::state_at(c, t - h).yaw) / (2 * h);
            CHECK(s.yaw_rate == doctest::Approx(yaw_rate).epsilon(1e-5));
        }
    }
    // In the stream: 200 Hz samples batched into the frames they precede, noisy but near the ideal.
    auto cfg = small(5);
    cfg.lidar = cfg.rgbd = cfg.stereo = false;
    cfg.frames = 20;
    const auto out = run(cfg);
    const auto batches = out.of(stream::RecordType::Imu, out.sensor("imu").id);
    REQUIRE(batches.size() == 20);
    CHECK(test::imu_of(*batches[0]).size() == 1);  // t = 0
    CHECK(test::imu_of(*batches[1]).size() == 20); // (0, 0.1]
    double gz = 0;
    std::size_t n = 0;
    for (const auto* b : batches)
        for (const auto& s : test::imu_of(*b)) {
            REQUIRE(s.stamp_ns <= b->meta.stamp_ns);
            gz += s.gyro[2], ++n;
        }
    CHECK(n == 381);
    CHECK(gz / n == doctest::Approx(cfg.trajectory.speed / cfg.trajectory.size).epsilon(0.01));
}

TEST_CASE("synthetic: the same seed gives the same records, another seed other ones") {
    const auto a = run(small(11)), b = run(small(11)), c = run(small(12));
    REQUIRE(a.records.size() == b.records.size());
    bool all_same = true;
    for (std::size_t i = 0; i < a.records.size(); ++i)
        all_same = all_same && a.records[i].type == b.records[i].type &&
                   a.records[i].payload == b.records[i].payload &&
                   a.records[i].meta.stamp_ns == b.records[i].meta.stamp_ns;
    CHECK(all_same);
    bool differs = false;
    for (std::size_t i = 0; i < std::min(a.records.size(), c.records.size()); ++i)
        differs = differs || a.records[i].payload != c.records[i].payload;
    CHECK(differs);
}

TEST_CASE("synthetic: through the tool, byte for byte apart from the provenance record") {
    const std::string dir = test::temp_dir();
    const std::string cmd =
        test::bin("slam-convert") + " synthetic --frames 3 --seed 9 --width 64 --height 48 --columns 256";
    REQUIRE(test::sh(cmd + " -o " + dir + "/a.slf").exit_code == 0);
    REQUIRE(test::sh(cmd + " -o " + dir + "/b.slf").exit_code == 0);
    const auto a = test::read_stream_file(dir + "/a.slf"), b = test::read_stream_file(dir + "/b.slf");
    CHECK(a.complete);
    REQUIRE(a.records.size() == b.records.size());
    for (std::size_t i = 0; i < a.records.size(); ++i)
        REQUIRE(a.records[i].payload == b.records[i].payload);
    // The files differ only inside the provenance record (its arguments name the output).
    const auto fa = test::read_file(dir + "/a.slf"), fb = test::read_file(dir + "/b.slf");
    CHECK(fa.size() == fb.size());
    const auto bad =
        test::sh(test::bin("slam-convert") + " synthetic --trajectory spiral -o " + dir + "/c.slf");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("spiral") != std::string::npos);
}
