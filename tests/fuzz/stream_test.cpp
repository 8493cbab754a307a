// The fuzz stage end to end: forwarding, perturbation records, stream perturbations, stereo pairs,
// reproducibility across thread counts, and the slam-fuzz tool itself.
#include "helpers.hpp"
#include "sample_streams.hpp"
#include "stream/opencv.hpp"
#include "stream/writer.hpp"
#include "support.hpp"

#include <cstring>
#include <doctest/doctest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <unistd.h>

using namespace slamfuse;
using stream::RecordType;
using test::OwnedRecord;

namespace {

constexpr auto kImage = static_cast<std::uint32_t>(RecordType::Image);
constexpr auto kCloud = static_cast<std::uint32_t>(RecordType::PointCloud);
constexpr auto kImuT = static_cast<std::uint32_t>(RecordType::Imu);
constexpr auto kPert = static_cast<std::uint32_t>(RecordType::Perturbation);
constexpr auto kProv = static_cast<std::uint32_t>(RecordType::Provenance);

test::SampleSpec spec5() {
    test::SampleSpec s;
    s.frames = 5;
    s.points = 500;
    return s;
}

/// Records that are not provenance (which holds the command line and the start time).
std::vector<OwnedRecord> content(const std::vector<OwnedRecord>& records) {
    std::vector<OwnedRecord> out;
    for (const auto& r : records)
        if (r.header.type != kProv) out.push_back(r);
    return out;
}

bool same(const OwnedRecord& a, const OwnedRecord& b) {
    return a.header.type == b.header.type && a.header.sensor_id == b.header.sensor_id &&
           a.header.frame_id == b.header.frame_id && a.header.stamp_ns == b.header.stamp_ns &&
           a.payload == b.payload;
}

std::string write_temp(const std::string& name, const std::string& text) {
    const std::string path = test::temp_dir() + "/" + name;
    std::vector<std::byte> bytes(text.size());
    std::memcpy(bytes.data(), text.data(), text.size());
    test::write_file(path, bytes);
    return path;
}

} // namespace

TEST_CASE("fuzz stream: frames no rule selects go out unchanged") {
    const auto input = test::sample_bytes(spec5());
    const auto out = test::fuzz_bytes(R"({"rules": [{"kinds": "camera", "frames": {"ids": [999]},
                                           "perturb": [{"kind": "blur", "k": 3}]}]})",
                                      input);
    const auto a = content(test::read_records(input)), b = content(test::read_records(out));
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        CHECK(same(a[i], b[i]));
}

TEST_CASE("fuzz stream: a perturbation record before each perturbed frame, ramps over the selected frames") {
    const auto records = test::read_records(test::fuzz_bytes(
        R"({"seed": 3, "rules": [{"name": "bright", "sensors": ["cam0"], "frames": {"ranges": [[1, 3]]},
             "perturb": [{"kind": "brightness", "delta": {"ramp": [0, 100]}}]}]})",
        test::sample_bytes(spec5())));
    std::map<std::uint64_t, double> delta;
    for (std::size_t i = 0; i < records.size(); ++i) {
        if (records[i].header.type != kPert) continue;
        const auto p = stream::decode<stream::Perturbation>(records[i].view());
        CHECK(p.rule == "bright");
        CHECK(p.kind == "brightness");
        delta[records[i].header.frame_id] = p.params.at("delta");
        REQUIRE(i + 1 < records.size());
        CHECK(records[i + 1].header.type == kImage); // the data it describes follows
        CHECK(records[i + 1].header.frame_id == records[i].header.frame_id);
    }
    CHECK(delta == std::map<std::uint64_t, double>{{1, 0.0}, {2, 50.0}, {3, 100.0}});
    for (const auto& r : test::of_sensor(records, test::kCamera, kImage)) {
        const auto image = stream::decode<stream::Image>(r.view());
        const auto f = static_cast<std::uint32_t>(r.header.frame_id);
        const int d = delta.contains(f) ? int(delta[f]) : 0;
        int wrong = 0;
        for (std::uint32_t y = 0; y < image.height; ++y)
            for (std::uint32_t x = 0; x < image.width; ++x)
                wrong += image.data[y * image.stride + x] != std::min(255, test::sample_pixel(f, x, y) + d);
        CHECK(wrong == 0);
    }
}

TEST_CASE("fuzz stream: drop, duplicate, delay and timestamp offset") {
    const auto input = test::sample_bytes(spec5());
    const auto in = test::read_records(input);
    const auto clouds_in = test::of_sensor(in, test::kLidar, kCloud);
    const auto imu_in = test::of_sensor(in, test::kImu, kImuT);
    const auto out = test::read_records(test::fuzz_bytes(R"({"rules": [
        {"sensors": "velo", "frames": {"ids": [1, 3]}, "perturb": [{"kind": "drop"}]},
        {"sensors": "imu0", "frames": {"ids": [2]}, "perturb": [{"kind": "duplicate"}, {"kind": "timestamp_offset", "offset_s": 0.25}]},
        {"sensors": "cam0", "perturb": [{"kind": "delay", "frames": 2}]}]})",
                                                         input));
    const auto clouds = test::of_sensor(out, test::kLidar, kCloud);
    REQUIRE(clouds.size() == 3);
    CHECK(same(clouds[0], clouds_in[0]));
    CHECK(same(clouds[1], clouds_in[2]));
    CHECK(same(clouds[2], clouds_in[4]));
    const auto imu = test::of_sensor(out, test::kImu, kImuT);
    REQUIRE(imu.size() == 5);
    CHECK(imu[2].payload == imu_in[1].payload);
    CHECK(imu[2].header.stamp_ns == imu_in[2].header.stamp_ns + 250'000'000);
    CHECK(same(imu[3], imu_in[3]));
    const auto images = test::of_sensor(out, test::kCamera, kImage);
    const auto images_in = test::of_sensor(in, test::kCamera, kImage);
    REQUIRE(images.size() == 3); // frames 0 and 1 have no data from two frames back
    for (std::size_t k = 0; k < 3; ++k) {
        CHECK(images[k].header.frame_id == k + 2);
        CHECK(images[k].payload == images_in[k].payload);
    }
}

TEST_CASE("fuzz stream: stereo pairs perturbed together, independently, or one side") {
    const std::string dir = test::temp_dir();
    std::vector<std::uint8_t> pixels(64 * 48, 128);
    auto stereo_stream = [&] {
        const int fd = test::bytes_fd({});
        {
            stream::Writer w(fd);
            w.write(stream::StreamInfo{"test", "stereo", "", {}});
            for (std::uint16_t id : {0, 1}) {
                stream::SensorInfo cam;
                cam.id = id;
                cam.name = id == 0 ? "left" : "right";
                cam.width = 64;
                cam.height = 48;
                w.write(cam);
            }
            stream::SensorInfo pair;
            pair.id = 2;
            pair.kind = stream::SensorKind::StereoPair;
            pair.name = "stereo";
            pair.members = {0, 1};
            w.write(pair);
            for (std::uint64_t f = 0; f < 3; ++f)
                for (std::uint16_t id : {0, 1})
                    w.write(RecordType::Image, {id, f, std::int64_t(f) * 100'000'000},
                            stream::encode(
                                stream::Image{64, 48, 64, stream::PixelFormat::Mono8, 0, pixels.data()}));
            w.finish();
        }
        std::vector<std::byte> bytes(static_cast<std::size_t>(::lseek(fd, 0, SEEK_END)));
        ::lseek(fd, 0, SEEK_SET);
        REQUIRE(::read(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size()));
        ::close(fd);
        return bytes;
    };
    const auto input = stereo_stream();
    auto run = [&](const std::string& mode) {
        return test::read_records(
            test::fuzz_bytes(R"({"seed": 5, "rules": [{"sensors": "stereo", "stereo": ")" + mode +
                                 R"(", "perturb": [{"kind": "noise", "stddev": 10}]}]})",
                             input));
    };
    const auto together = run("together"), independent = run("independent"), left = run("left");
    const auto lt = test::of_sensor(together, 0, kImage), rt = test::of_sensor(together, 1, kImage);
    const auto li = test::of_sensor(independent, 0, kImage), ri = test::of_sensor(independent, 1, kImage);
    const auto ll = test::of_sensor(left, 0, kImage), rl = test::of_sensor(left, 1, kImage);
    const auto original = test::of_sensor(test::read_records(input), 1, kImage);
    REQUIRE(lt.size() == 3);
    for (std::size_t f = 0; f < 3; ++f) {
        CHECK(lt[f].payload == rt[f].payload);       // the same draws on both sides
        CHECK(lt[f].payload != original[f].payload); // and they did change
        CHECK(li[f].payload != ri[f].payload);
        CHECK(ll[f].payload != original[f].payload);
        CHECK(rl[f].payload == original[f].payload);
    }
    std::size_t perturbations = 0;
    for (const auto& r : left)
        perturbations += r.header.type == kPert;
    CHECK(perturbations == 3);
}

TEST_CASE("fuzz stream: slam-fuzz gives the same bytes for any thread count, and differs with the seed") {
    const std::string dir = test::temp_dir();
    REQUIRE(test::sh(test::bin("stream-fixture") +
                     " make --frames 4 --width 640 --height 480 --points 5000 > " + dir + "/in.slf")
                .exit_code == 0);
    auto config = [&](int seed) {
        return write_temp("c" + std::to_string(seed) + ".json",
                          R"({"seed": )" + std::to_string(seed) + R"(, "rules": [
            {"kinds": "camera", "frames": {"every": 2}, "perturb": [{"kind": "noise", "stddev": 12}, {"kind": "blur", "k": 5},
                                                                  {"kind": "salt_pepper", "fraction": 0.01}]},
            {"kinds": "depth", "perturb": [{"kind": "depth_noise"}, {"kind": "depth_holes", "fraction": 0.1}]},
            {"kinds": "lidar", "perturb": [{"kind": "dropout", "probability": 0.3}, {"kind": "range_noise", "stddev_m": 0.02}]},
            {"kinds": "imu", "perturb": [{"kind": "imu_noise", "gyro_stddev": 0.01}]}]})");
    };
    const std::string c1 = config(1), c2 = config(2);
    auto run = [&](const std::string& cfg, int threads, const std::string& name) {
        const auto r = test::sh(test::bin("slam-fuzz") + " -c " + cfg + " --threads " +
                                std::to_string(threads) + " < " + dir + "/in.slf > " + dir + "/" + name);
        REQUIRE(r.exit_code == 0);
        return content(test::read_records(test::read_file(dir + "/" + name)));
    };
    const auto one = run(c1, 1, "t1.slf"), three = run(c1, 3, "t3.slf"), other = run(c2, 3, "s2.slf");
    REQUIRE(one.size() == three.size());
    bool all_same = true, differs = false;
    for (std::size_t i = 0; i < one.size(); ++i)
        all_same &= same(one[i], three[i]);
    for (std::size_t i = 0; i < std::min(one.size(), other.size()); ++i)
        differs |= !same(one[i], other[i]);
    CHECK(all_same);
    CHECK(differs);
    // Piped input gives the same stream as a mapped file.
    REQUIRE(
        test::sh("cat " + dir + "/in.slf | " + test::bin("slam-fuzz") + " -c " + c1 + " > " + dir + "/p.slf")
            .exit_code == 0);
    const auto piped = content(test::read_records(test::read_file(dir + "/p.slf")));
    REQUIRE(piped.size() == one.size());
    for (std::size_t i = 0; i < one.size(); ++i)
        CHECK(same(piped[i], one[i]));
}

TEST_CASE("fuzz stream: --explain, ramps on a pipe, a named sensor missing, a truncated input") {
    const std::string dir = test::temp_dir();
    REQUIRE(test::sh(test::bin("stream-fixture") + " make --frames 10 > " + dir + "/in.slf").exit_code == 0);
    const std::string ramp =
        write_temp("ramp.json", R"({"rules": [{"sensors": "cam0", "frames": {"ranges": [[2, 5]]},
        "perturb": [{"kind": "brightness", "delta": {"ramp": [10, 40]}}]}]})");
    const auto explain = test::sh(test::bin("slam-fuzz") + " --explain -c " + ramp + " < " + dir + "/in.slf");
    CHECK(explain.exit_code == 0);
    CHECK(explain.out.find("cam0 (camera): 4 of 10 frames: 2-5") != std::string::npos);
    CHECK(explain.out.find("ramp 10 -> 40") != std::string::npos);
    const auto piped =
        test::sh("cat " + dir + "/in.slf | " + test::bin("slam-fuzz") + " -c " + ramp + " > /dev/null");
    CHECK(piped.exit_code == 2);
    CHECK(piped.err.find("not a pipe") != std::string::npos);

    const std::string missing =
        write_temp("missing.json", R"({"rules": [{"sensors": ["cam9"], "perturb": [{"kind": "drop"}]}]})");
    const auto m =
        test::sh(test::bin("slam-fuzz") + " -c " + missing + " < " + dir + "/in.slf > " + dir + "/m.slf");
    CHECK(m.exit_code == 2);
    CHECK(m.err.find("$.rules[0].sensors[0]: no sensor named \"cam9\"") != std::string::npos);
    const std::string wrong = write_temp(
        "wrong.json", R"({"rules": [{"sensors": ["velo"], "perturb": [{"kind": "blur", "k": 3}]}]})");
    const auto w =
        test::sh(test::bin("slam-fuzz") + " -c " + wrong + " < " + dir + "/in.slf > " + dir + "/w.slf");
    CHECK(w.exit_code == 2);
    CHECK(w.err.find("$.rules[0].perturb[0].kind: blur perturbs camera data") != std::string::npos);

    REQUIRE(
        test::sh(test::bin("stream-fixture") + " make --frames 3 --no-end > " + dir + "/cut.slf").exit_code ==
        0);
    const std::string blur =
        write_temp("blur.json", R"({"rules": [{"kinds": "camera", "perturb": [{"kind": "blur", "k": 3}]}]})");
    const auto cut =
        test::sh(test::bin("slam-fuzz") + " -c " + blur + " < " + dir + "/cut.slf > " + dir + "/cut-out.slf");
    CHECK(cut.exit_code == 3);
    const auto after = test::sh(test::bin("stream-fixture") + " scan < " + dir + "/cut-out.slf");
    CHECK(after.exit_code == 3); // the output is marked truncated too
    const auto records = test::sh("wc -c < " + dir + "/cut-out.slf");
    CHECK(std::stoul(records.out) > 64 * 20); // but every good record before the fault went out
}

TEST_CASE("fuzz stream: time ranges, every Nth and random windows select the frames they say") {
    test::SampleSpec spec;
    spec.frames = 100; // 10 Hz: frame f at f / 10 s
    const auto input = test::sample_bytes(spec);
    auto selected = [&](const std::string& frames) {
        const auto out = test::read_records(
            test::fuzz_bytes(R"({"seed": 9, "rules": [{"sensors": "cam0", "frames": )" + frames +
                                 R"(, "perturb": [{"kind": "brightness", "delta": 1}]}]})",
                             input));
        std::vector<std::uint64_t> ids;
        for (const auto& r : out)
            if (r.header.type == kPert) ids.push_back(r.header.frame_id);
        return ids;
    };
    std::vector<std::uint64_t> want;
    for (std::uint64_t f = 10; f <= 20; ++f)
        want.push_back(f);
    CHECK(selected(R"({"times": [[0.95, 2.05]]})") == want);
    CHECK(selected(R"({"every": {"n": 25, "offset": 3}})") == std::vector<std::uint64_t>{3, 28, 53, 78});
    const auto windows = selected(R"({"random_windows": {"duration_s": 1.0, "fraction": 0.35}})");
    CHECK(windows.size() >= 29); // floor(0.35 x 9.9 s / 1 s) = 3 windows of 10 frames
    CHECK(windows.size() <= 31);
    CHECK(windows == selected(R"({"random_windows": {"duration_s": 1.0, "fraction": 0.35}})"));
    std::size_t runs = 1;
    for (std::size_t i = 1; i < windows.size(); ++i)
        runs += windows[i] != windows[i - 1] + 1;
    CHECK(runs <= 3);
}

TEST_CASE("fuzz stream: every example config parses and explains") {
    const std::string dir = test::temp_dir();
    REQUIRE(test::sh(test::bin("stream-fixture") + " make --frames 20 > " + dir + "/in.slf").exit_code == 0);
    const auto list = test::sh(std::string("ls ") + SLAMFUSE_SOURCE_DIR + "/examples/fuzz-*.json");
    REQUIRE(list.exit_code == 0);
    std::istringstream files(list.out);
    std::string file;
    int count = 0;
    while (files >> file) {
        if (file.ends_with(".schema.json")) continue;
        CAPTURE(file);
        const auto run = test::sh(test::bin("slam-fuzz") + " --explain -c " + file + " < " + dir + "/in.slf");
        CHECK(run.exit_code == 0);
        CHECK(run.out.find("rule ") != std::string::npos);
        ++count;
    }
    CHECK(count >= 3);
}

TEST_CASE("fuzz stream: real TUM RGB-D frames through the stage: colour brightness and depth range limits") {
    const std::string tum = test::data_dir("tum/rgbd_dataset_freiburg3_teddy");
    const std::vector<std::pair<std::string, std::string>> frames = {
        {"1341841873.405959", "1341841873.405990"}, {"1341841873.441849", "1341841873.441855"}};
    std::vector<cv::Mat> rgb, depth;
    for (const auto& [r, d] : frames) {
        cv::Mat bgr = cv::imread(tum + "/rgb/" + r + ".png", cv::IMREAD_COLOR);
        REQUIRE_MESSAGE(!bgr.empty(), "cannot read TUM images (set SLAM_DATA)");
        cv::Mat colour;
        cv::cvtColor(bgr, colour, cv::COLOR_BGR2RGB);
        rgb.push_back(colour);
        depth.push_back(cv::imread(tum + "/depth/" + d + ".png", cv::IMREAD_UNCHANGED));
        REQUIRE(depth.back().type() == CV_16U);
    }
    const int fd = test::bytes_fd({});
    {
        stream::Writer w(fd);
        w.write(stream::StreamInfo{"tum", "fr3/teddy", tum, {}});
        stream::SensorInfo cam;
        cam.id = 0;
        cam.name = "rgb";
        cam.width = 640;
        cam.height = 480;
        cam.format = stream::PixelFormat::Rgb8;
        w.write(cam);
        stream::SensorInfo dep = cam;
        dep.id = 1;
        dep.kind = stream::SensorKind::Depth;
        dep.name = "depth";
        dep.format = stream::PixelFormat::Depth16;
        dep.depth_scale = 5000;
        w.write(dep);
        for (std::uint64_t f = 0; f < frames.size(); ++f) {
            const std::int64_t stamp = std::int64_t(f) * 33'000'000;
            w.write(RecordType::Image, {0, f, stamp},
                    stream::encode(stream::as_image(rgb[f], stream::PixelFormat::Rgb8)));
            w.write(RecordType::Depth, {1, f, stamp},
                    stream::encode(stream::as_image(depth[f], stream::PixelFormat::Depth16, 5000)));
        }
        w.finish();
    }
    std::vector<std::byte> input(static_cast<std::size_t>(::lseek(fd, 0, SEEK_END)));
    ::lseek(fd, 0, SEEK_SET);
    REQUIRE(::read(fd, input.data(), input.size()) == static_cast<ssize_t>(input.size()));
    ::close(fd);

    const auto out = test::read_records(test::fuzz_bytes(R"({"rules": [
        {"sensors": "rgb", "frames": {"ids": [1]}, "perturb": [{"kind": "brightness", "delta": 50}]},
        {"kinds": "depth", "perturb": [{"kind": "depth_range", "min_m": 0.8, "max_m": 1.6}]}]})",
                                                         input));
    const auto images = test::of_sensor(out, 0, kImage);
    const auto depths = test::of_sensor(out, 1, static_cast<std::uint32_t>(RecordType::Depth));
    REQUIRE(images.size() == 2);
    REQUIRE(depths.size() == 2);
    const cv::Mat same0 = stream::as_mat(stream::decode<stream::Image>(images[0].view()));
    CHECK(cv::norm(same0, rgb[0], cv::NORM_INF) == 0); // frame 0 not selected: untouched
    const cv::Mat bright = stream::as_mat(stream::decode<stream::Image>(images[1].view()));
    std::size_t wrong = 0;
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 640 * 3; ++x) {
            const int a = rgb[1].ptr<std::uint8_t>(y)[x];
            wrong += bright.ptr<std::uint8_t>(y)[x] != std::min(255, a + 50);
        }
    CHECK(wrong == 0);
    for (std::size_t f = 0; f < 2; ++f) {
        const auto image = stream::decode<stream::Image>(depths[f].view());
        CHECK(image.depth_scale == 5000);
        const cv::Mat limited = stream::as_mat(image);
        std::size_t bad = 0, kept = 0;
        for (int y = 0; y < 480; ++y)
            for (int x = 0; x < 640; ++x) {
                const int raw = depth[f].at<std::uint16_t>(y, x);
                const int want = raw >= 4000 && raw <= 8000 ? raw : 0; // 0.8 m and 1.6 m at 5000 per metre
                bad += limited.at<std::uint16_t>(y, x) != want;
                kept += want != 0;
            }
        CHECK(bad == 0);
        CHECK(kept > 10000);
    }
}
