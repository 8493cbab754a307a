// slam-convert: datasets into a slamfuse stream; `info` looks inside a stream; `export` writes trajectories.
#include "cli/options.hpp"
#include "datasets/readers/euroc.hpp"
#include "datasets/export/export.hpp"
#include "datasets/readers/kitti/kitti.hpp"
#include "datasets/readers/rosbag/rosbag.hpp"
#include "datasets/synthetic/generator.hpp"
#include "datasets/readers/tum/tum.hpp"
#include "datasets/readers/uzh_fpv.hpp"
#include "stream/reader.hpp"
#include "stream/summary.hpp"
#include "stream/writer.hpp"

#include <cstdio>
#include <functional>

using namespace slamfuse;

namespace {

int info(const cli::StreamOptions& io, bool json, bool verify) {
    stream::ReaderOptions options;
    options.verify_payload_crc = verify;
    stream::Reader reader(cli::open_input(io.input, io.force), options);
    const stream::StreamSummary summary = stream::summarize(reader);
    if (summary.good_bytes == 0) throw cli::Failure(summary.error, cli::kCorrupt); // not a stream at all
    std::fputs((json ? stream::to_json(summary) : stream::to_text(summary)).c_str(), stdout);
    std::fflush(stdout);
    if (!summary.complete) throw cli::Failure(summary.error, cli::kCorrupt);
    return cli::kOk;
}

/// Runs one reader into the output; the end record goes out only when the reader succeeded.
int convert(const cli::StreamOptions& io, int argc, char** argv,
            const std::function<datasets::ConvertReport(datasets::ConvertContext&)>& reader) {
    stream::Writer writer(cli::open_output(io.output, io.force));
    datasets::ConvertContext context{writer, cli::provenance(argc, argv)};
    const datasets::ConvertReport report = reader(context); // a DatasetError exits 1, with no end record
    writer.finish();
    for (const std::string& w : report.warnings)
        cli::warn(w);
    return cli::kOk;
}

} // namespace

int main(int argc, char** argv) {
    return cli::run("slam-convert", [&]() -> int {
        auto app_ptr =
            cli::make_app("Convert SLAM datasets into one slamfuse stream, and look inside streams.");
        CLI::App& app = *app_ptr;
        app.require_subcommand(1);

        cli::StreamOptions io;
        bool json = false, verify = false;
        auto* info_cmd = app.add_subcommand(
            "info", "print a stream's info, sensors, record counts, time span, and whether it is complete");
        cli::add_input(*info_cmd, io);
        info_cmd->add_flag("--json", json, "print one JSON document (schema slamfuse.info/1)");
        info_cmd->add_flag("--verify", verify, "also check every payload CRC");

        datasets::KittiOptions kitti;
        auto* kitti_cmd = app.add_subcommand("kitti", "KITTI raw drive folder or odometry sequence folder");
        kitti_cmd->add_option("path", kitti.path, "DATE/DATE_drive_NNNN_sync/ or dataset/sequences/NN/")
            ->required();
        kitti_cmd->add_flag("!--no-lidar", kitti.lidar, "leave out the Velodyne scans");
        kitti_cmd->add_flag("!--no-images", kitti.images, "leave out the camera images");

        datasets::TumOptions tum;
        auto* tum_cmd = app.add_subcommand("tum", "TUM RGB-D folder (rgb.txt, depth.txt, groundtruth.txt)");
        tum_cmd->add_option("path", tum.path, "rgbd_dataset_freiburgN_NAME/")->required();
        tum_cmd->add_option("--camera", tum.camera_file,
                            "camera file 'fx fy cx cy [d0..d4]' (default: from the folder name)");
        tum_cmd
            ->add_option("--max-difference", tum.max_difference_s,
                         "largest rgb-depth time difference to pair, s")
            ->capture_default_str();
        tum_cmd->add_option("--offset", tum.offset_s, "time offset added to depth stamps, s")
            ->capture_default_str();
        tum_cmd->add_option("--depth-scale", tum.depth_scale, "raw depth units per metre")
            ->capture_default_str();

        datasets::EurocOptions euroc;
        auto* euroc_cmd = app.add_subcommand("euroc", "EuRoC MAV ASL folder (mav0/ or its parent)");
        euroc_cmd->add_option("path", euroc.path, "MH_01_easy/ or MH_01_easy/mav0/")->required();
        euroc_cmd->add_option("--groundtruth", euroc.groundtruth,
                              "ground truth as a TUM or EuRoC trajectory file");

        datasets::UzhFpvOptions uzh;
        auto* uzh_cmd =
            app.add_subcommand("uzh-fpv", "UZH-FPV text layout (left_images.txt, imu.txt, groundtruth.txt)");
        uzh_cmd->add_option("path", uzh.path, "the sequence folder")->required();
        uzh_cmd->add_option("--calibration", uzh.calibration,
                            "Kalibr camchain-imucam yaml (default: *camchain*.yaml in the folder)");
        uzh_cmd->add_option("--groundtruth", uzh.groundtruth,
                            "ground truth file (default: groundtruth.txt in the folder)");

        // ROS 1 bags: the generic reader and two datasets with their default topics.
        std::vector<std::pair<CLI::App*, datasets::RosbagOptions>> bags;
        for (const auto& [name, what] : std::vector<std::pair<std::string, std::string>>{
                 {"rosbag", "a ROS 1 bag: PointCloud2, Image, Imu and pose topics chosen by flags"},
                 {"newer-college", "a Newer College ROS 1 bag (Ouster, camera and IMU topics by default)"},
                 {"darpa-subt",
                  "a DARPA SubT ROS 1 bag (Velodyne/Ouster, camera, IMU, odometry by default)"}}) {
            bags.emplace_back(app.add_subcommand(name, what), datasets::RosbagOptions{});
            bags.back().second.dataset = name;
        }
        for (auto& [cmd, b] : bags) {
            const datasets::RosbagTopics d = datasets::default_topics(b.dataset);
            const auto dflt = [](const std::string& v) {
                return v.empty() ? std::string("the only one") : v;
            };
            cmd->add_option("path", b.path,
                            "FILE.bag, or a folder of the extracted layout (docs/datasets.md)")
                ->required();
            cmd->add_option("--lidar-topic", b.topics.lidar,
                            "sensor_msgs/PointCloud2 topic (default: " + dflt(d.lidar) + ")");
            cmd->add_option("--image-topic", b.topics.image,
                            "sensor_msgs/Image or CompressedImage topic (default: " + dflt(d.image) + ")");
            cmd->add_option("--imu-topic", b.topics.imu,
                            "sensor_msgs/Imu topic (default: " + dflt(d.imu) + ")");
            cmd->add_option("--pose-topic", b.topics.pose,
                            "ground-truth pose topic, /tf@CHILD for a tf frame (default: " +
                                (b.dataset == "rosbag" ? dflt(d.pose) : std::string("none")) + ")");
            cmd->add_option("--camera-info-topic", b.topics.camera_info,
                            "sensor_msgs/CameraInfo topic of the camera (default: camera_info beside the "
                            "image topic)");
            cmd->add_option("--body-frame", b.body_frame,
                            "frame the extrinsics from /tf_static are relative to (default: base_link, "
                            "else the IMU's frame_id, else the LiDAR's)");
            cmd->add_option("--groundtruth", b.groundtruth, "ground truth as a TUM or EuRoC trajectory file");
            cmd->add_option("--sync-hz", b.sync_hz, "resample every sensor to this frame rate (0: off)")
                ->capture_default_str();
        }

        datasets::synthetic::GeneratorConfig synth;
        std::string sensors = "lidar,rgbd,imu", shape = "loop";
        auto* synth_cmd = app.add_subcommand(
            "synthetic", "a known trajectory through a procedural scene, with exact ground truth");
        synth_cmd->add_option("--sensors", sensors, "any of lidar,rgbd,stereo,imu")->capture_default_str();
        synth_cmd->add_option("--frames", synth.frames, "frames to generate")->capture_default_str();
        synth_cmd->add_option("--seed", synth.seed, "the same seed gives the same bytes")
            ->capture_default_str();
        synth_cmd->add_option("--trajectory", shape, "loop, figure-eight or corridor")->capture_default_str();
        synth_cmd->add_option("--speed", synth.trajectory.speed, "m/s")->capture_default_str();
        synth_cmd
            ->add_option("--size", synth.trajectory.size,
                         "loop radius / figure-eight half width / corridor sway period, m")
            ->capture_default_str();
        synth_cmd->add_option("--rate", synth.rate_hz, "frames per second")->capture_default_str();
        synth_cmd->add_option("--beams", synth.lidar_config.beams, "LiDAR beams (16, 32, 64)")
            ->capture_default_str();
        synth_cmd->add_option("--columns", synth.lidar_config.columns, "LiDAR azimuth steps a revolution")
            ->capture_default_str();
        synth_cmd->add_option("--fov-up", synth.lidar_config.fov_up_deg, "deg")->capture_default_str();
        synth_cmd->add_option("--fov-down", synth.lidar_config.fov_down_deg, "deg")->capture_default_str();
        synth_cmd
            ->add_option("--lidar-period", synth.lidar_config.period,
                         "s a LiDAR revolution (0: every column at the stamp, no motion distortion)")
            ->capture_default_str();
        synth_cmd->add_option("--range-noise", synth.lidar_config.range_noise, "LiDAR range noise sigma, m")
            ->capture_default_str();
        synth_cmd->add_option("--width", synth.camera.width, "camera image width")->capture_default_str();
        synth_cmd->add_option("--height", synth.camera.height, "camera image height")->capture_default_str();

        datasets::ExportOptions exp;
        std::string exp_format = "tum", frames;
        cli::StreamOptions exp_io;
        auto* export_cmd = app.add_subcommand(
            "export", "write a stream's ground truth or estimates as a TUM, KITTI or EuRoC file, "
                      "and its images as PNG");
        cli::add_input(*export_cmd, exp_io);
        export_cmd->add_option("--what", exp.what, "gt or est")->capture_default_str();
        export_cmd->add_option("--format", exp_format, "tum, kitti or euroc")->capture_default_str();
        export_cmd->add_option("-o,--output", exp.output, "trajectory file ('-' = stdout, '' = none)")
            ->capture_default_str();
        export_cmd->add_option("--sensor", exp.sensor, "the pose sensor, when the stream has several");
        export_cmd->add_option("--times", exp.times, "KITTI: also write the stamps (s) to this file");
        export_cmd->add_option("--images", exp.images_dir, "write images as PNG to DIR/<sensor>/<frame>.png");
        export_cmd->add_option("--frames", frames, "frame range A:B (inclusive) of the images");
        export_cmd->add_option("--image-sensor", exp.image_sensors,
                               "only these camera/depth sensors (repeatable)");

        for (auto* sub : {kitti_cmd, tum_cmd, euroc_cmd, uzh_cmd, synth_cmd})
            cli::add_output(*sub, io);
        for (auto& [cmd, b] : bags)
            cli::add_output(*cmd, io);

        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        if (*info_cmd) return info(io, json, verify);
        if (*kitti_cmd)
            return convert(io, argc, argv, [&](auto& c) { return datasets::convert_kitti(kitti, c); });
        if (*tum_cmd) return convert(io, argc, argv, [&](auto& c) { return datasets::convert_tum(tum, c); });
        if (*euroc_cmd)
            return convert(io, argc, argv, [&](auto& c) { return datasets::convert_euroc(euroc, c); });
        if (*uzh_cmd)
            return convert(io, argc, argv, [&](auto& c) { return datasets::convert_uzh_fpv(uzh, c); });
        for (auto& [cmd, b] : bags)
            if (*cmd) {
                if (b.sync_hz < 0) throw cli::UsageError("--sync-hz must be >= 0");
                return convert(io, argc, argv, [&](auto& c) { return datasets::convert_rosbag(b, c); });
            }
        if (*export_cmd) {
            if (exp.what != "gt" && exp.what != "est")
                throw cli::UsageError("--what must be gt or est, not '" + exp.what + "'");
            try {
                exp.format = geometry::trajectory_format_from_string(exp_format);
            } catch (const std::invalid_argument& e) {
                throw cli::UsageError(e.what());
            }
            if (!frames.empty()) {
                unsigned long long a = 0, b = 0;
                if (std::sscanf(frames.c_str(), "%llu:%llu", &a, &b) != 2 || b < a)
                    throw cli::UsageError("--frames wants A:B with A <= B, not '" + frames + "'");
                exp.first_frame = a, exp.last_frame = b;
            }
            stream::Reader reader(cli::open_input(exp_io.input, exp_io.force));
            const auto r = datasets::export_stream(reader, exp);
            if (!exp.images_dir.empty())
                std::fprintf(stderr, "slam-convert: %zu images written to %s\n", r.images,
                             exp.images_dir.c_str());
            return cli::kOk;
        }
        if (*synth_cmd) {
            try {
                datasets::synthetic::set_sensors(synth, sensors);
                synth.trajectory.shape = datasets::synthetic::shape_from_string(shape);
            } catch (const std::invalid_argument& e) {
                throw cli::UsageError(e.what());
            }
            // The camera's principal point at the image centre, the focal length for a 65 deg horizontal
            // view.
            synth.camera.cx = (synth.camera.width - 1) / 2.0;
            synth.camera.cy = (synth.camera.height - 1) / 2.0;
            synth.camera.fx = synth.camera.fy = synth.camera.width / (2 * 0.637);
            return convert(io, argc, argv, [&](auto& c) { return datasets::synthetic::generate(synth, c); });
        }
        return cli::kOk;
    });
}
