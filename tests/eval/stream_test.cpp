// slam-eval stream mode on a stream built with stream::Writer: known poses, images, depth, scans,
// timings, a perturbation and a crash; summary, per-frame CSV, --emit-stream, --check, truncation.
#include "geometry/se3.hpp"
#include "stream/error.hpp"
#include "stream/reader.hpp"
#include "stream/writer.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

using namespace slamfuse;
using namespace slamfuse::stream;
using nlohmann::json;

namespace {

constexpr int kFrames = 10;
int frames_written = kFrames;
double frame5_qw = 1;     // w of the estimate's quaternion at frame 5 (x = y = z = 0)
bool transported = false; // frame f's timing also reports 3 (f + 1) ms of CPU, 2 (f + 1) ms of transport
bool with_final = false;  // after the frames, a final trajectory: each frame's estimate 0.3 m to the side

/// Camera 16x8: left half 0, right half 100 (brightness 50, contrast 50; Sobel x gives 4 x 100 on the
/// two columns beside the edge: Tenengrad 2 x 8 x 400 / 128 = 50). Depth 4x2 with 2 of 8 pixels empty.
/// Scans of three points at ranges 1, 2, 3. Ground truth 1 m steps along x; the estimate 0.1 m to the side.
/// Frame f takes f + 1 ms and reports f + 1 MiB of peak memory; frame 3 is blurred; frame 8 crashes.
void write_test_stream(const std::string& path, bool finish) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(fd >= 0);
    {
        Writer w(fd);
        w.write(StreamInfo{"test", "eval", "tests/eval", {}});
        SensorInfo cam;
        cam.id = 0, cam.kind = SensorKind::Camera, cam.name = "cam0", cam.width = 16, cam.height = 8;
        SensorInfo depth;
        depth.id = 1, depth.kind = SensorKind::Depth, depth.name = "depth", depth.width = 4, depth.height = 2;
        depth.format = PixelFormat::Depth16, depth.depth_scale = 5000;
        SensorInfo lidar;
        lidar.id = 2, lidar.kind = SensorKind::Lidar, lidar.name = "lidar";
        SensorInfo gt;
        gt.id = 3, gt.kind = SensorKind::GroundTruth, gt.name = "gt", gt.reference = "body";
        SensorInfo est;
        est.id = 4, est.kind = SensorKind::Estimate, est.name = "est", est.reference = "body",
        est.algorithm = "test";
        for (const auto& s : {cam, depth, lidar, gt, est})
            w.write(s);
        std::vector<std::uint8_t> pixels(16 * 8);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 16; ++x)
                pixels[y * 16 + x] = x < 8 ? 0 : 100;
        const std::vector<std::uint16_t> depth_px{0, 5000, 5000, 5000, 5000, 0, 5000, 5000};
        const std::vector<Point> points{{1, 0, 0, 0, 0, 0, 0}, {0, 2, 0, 0, 0, 0, 0}, {0, 0, 3, 0, 0, 0, 0}};
        for (int f = 0; f < frames_written; ++f) {
            const std::int64_t stamp = 1'000'000'000 + f * 100'000'000LL;
            const auto meta = [&](std::uint16_t id) { return RecordMeta{id, std::uint64_t(f), stamp}; };
            if (f == 3) w.write(meta(0), Perturbation{"r1", "blur", {{"k", 5}}});
            w.write(RecordType::Image, meta(0),
                    encode(Image{16, 8, 16, PixelFormat::Mono8, 0, pixels.data()}));
            w.write(RecordType::Depth, meta(1),
                    encode(Image{4, 2, 8, PixelFormat::Depth16, 5000,
                                 reinterpret_cast<const std::uint8_t*>(depth_px.data())}));
            w.write(meta(2), PointCloud{points});
            w.write(RecordType::GroundTruthPose, meta(3),
                    encode(PoseRecord{{{1.0 * f, 0, 0}, {0, 0, 0, 1}}, 0}));
            w.write(RecordType::EstimatedPose, meta(4),
                    encode(PoseRecord{{{1.0 * f, 0.1, 0}, {0, 0, 0, f == 5 ? frame5_qw : 1.0}}, 0}));
            const std::int64_t ms = (f + 1) * 1'000'000LL;
            w.write(meta(4),
                    Timing{ms, transported ? 3 * ms : 0, transported ? 2 * ms : 0, (f + 1) * 1024LL * 1024});
            if (f == 8) w.write(meta(4), Event{EventKind::Crashed, "segfault"});
        }
        for (int f = 0; with_final && f < frames_written; ++f)
            w.write(RecordType::EstimatedPose,
                    RecordMeta{4, std::uint64_t(f), 1'000'000'000 + f * 100'000'000LL},
                    encode(PoseRecord{{{1.0 * f, 0.3, 0}, {0, 0, 0, 1}}, kPoseFinal}));
        if (finish) w.finish();
    }
    ::close(fd);
}

std::string text_of(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

TEST_CASE("stream mode: trajectory, timing, memory, input metrics, failure") {
    const std::string dir = test::temp_dir();
    write_test_stream(dir + "/in.slf", true);
    const test::Run r = test::sh(test::bin("slam-eval") + " --json --align none -i " + dir +
                                 "/in.slf --per-frame " + dir + "/f.csv");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const json j = json::parse(r.out);
    CHECK(j["mode"] == "stream");
    CHECK(j["pairs"] == kFrames);
    CHECK(j["ape"]["trans"]["rmse"].get<double>() == doctest::Approx(0.1));
    CHECK(j["ape"]["trans"]["std"].get<double>() == doctest::Approx(0).epsilon(1e-12));
    CHECK(j["rpe"]["trans"]["max"].get<double>() == doctest::Approx(0));
    CHECK(j["rpe"]["trans"]["n"] == kFrames - 1);
    const json& t = j["timing"];
    CHECK(t["compute_ms"]["mean"].get<double>() == doctest::Approx(5.5));
    CHECK(t["compute_ms"]["median"].get<double>() == doctest::Approx(5.5));
    CHECK(t["compute_ms"]["p95"].get<double>() == doctest::Approx(9.55)); // rank 8.55 of 1..10
    CHECK(t["compute_ms"]["max"].get<double>() == doctest::Approx(10));
    CHECK(t["total_s"].get<double>() == doctest::Approx(0.055));
    CHECK(t["fps"].get<double>() == doctest::Approx(10 / 0.055));
    CHECK_FALSE(t.contains("transport_ms")); // an in-process run moves nothing
    CHECK_FALSE(t.contains("cpu_ms"));       // and this one recorded no CPU time
    CHECK(j["memory"]["peak_rss_mb"].get<double>() == doctest::Approx(10));
    const json& in = j["input_metrics"];
    CHECK(in["brightness"]["mean"].get<double>() == doctest::Approx(50));
    CHECK(in["contrast"]["mean"].get<double>() == doctest::Approx(50));
    CHECK(in["sharpness"]["mean"].get<double>() == doctest::Approx(50));
    CHECK(in["keypoints"]["max"].get<double>() == 0); // ORB finds nothing within its 31-pixel border
    CHECK(in["brightness"]["n"] == kFrames);
    CHECK(in["depth_valid_ratio"]["mean"].get<double>() == doctest::Approx(0.75));
    CHECK(in["lidar_points"]["mean"].get<double>() == 3);
    CHECK(in["lidar_mean_range"]["mean"].get<double>() == doctest::Approx(2));
    CHECK(j["failure"]["failed"] == true);
    CHECK(j["failure"]["first_frame"] == 8);
    CHECK(j["failure"]["reason"] == "event crashed at frame 8: segfault");
    CHECK(j["stream"]["by_type"]["estimated-pose"] == kFrames);

    std::istringstream csv(text_of(dir + "/f.csv"));
    std::string line;
    std::getline(csv, line);
    CHECK(line ==
          "time,frame,ape,rpe,brightness,contrast,depth_valid_ratio,keypoints,lidar_mean_range,lidar_points,"
          "sharpness,perturbation,compute_ms");
    std::vector<std::string> rows;
    while (std::getline(csv, line))
        rows.push_back(line);
    REQUIRE(rows.size() == kFrames);
    CHECK(rows[0] == "1.000000000,0,0.1,,50,50,0.75,0,2,3,50,,1");
    CHECK(rows[3] == "1.300000000,3,0.1,0,50,50,0.75,0,2,3,50,blur(k=5),4");

    CHECK(test::sh(test::bin("slam-eval") + " --check --align none -i " + dir + "/in.slf").exit_code == 1);
    const test::Run no_events =
        test::sh(test::bin("slam-eval") + " --check --align none --no-fail-events -i " + dir + "/in.slf");
    INFO(no_events.err);
    CHECK(no_events.exit_code == 0);
    const test::Run stuck =
        test::sh(test::bin("slam-eval") + " --json --align none --fail-time 0.0075 --no-fail-events -i " +
                 dir + "/in.slf");
    CHECK(json::parse(stuck.out)["failure"]["first_frame"] == 7); // frame 7 takes 8 ms
}

TEST_CASE("stream mode: CPU and transport times are summarised apart from the compute (wall) time") {
    const std::string dir = test::temp_dir();
    transported = true;
    write_test_stream(dir + "/in.slf", true);
    transported = false;
    const test::Run r = test::sh(test::bin("slam-eval") + " --json --align none -i " + dir + "/in.slf");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const json t = json::parse(r.out)["timing"];
    // Transport 2, 4, ..., 20 ms: median 11; p95 at rank 0.95 x 9 = 8.55 between 18 and 20: 19.1.
    CHECK(t["transport_ms"]["median"].get<double>() == doctest::Approx(11));
    CHECK(t["transport_ms"]["p95"].get<double>() == doctest::Approx(19.1));
    // CPU 3, 6, ..., 30 ms (threads working in parallel): median 16.5; p95 27 + 0.55 x 3 = 28.65.
    CHECK(t["cpu_ms"]["median"].get<double>() == doctest::Approx(16.5));
    CHECK(t["cpu_ms"]["p95"].get<double>() == doctest::Approx(28.65));
    CHECK(t["compute_ms"]["median"].get<double>() == doctest::Approx(5.5)); // compute stays the wall time
    CHECK(t["total_s"].get<double>() == doctest::Approx(0.055));
}

TEST_CASE("--emit-stream forwards every record and adds a metric record per frame") {
    const std::string dir = test::temp_dir();
    write_test_stream(dir + "/in.slf", true);
    const test::Run r = test::sh(test::bin("slam-eval") + " --json --align none --emit-stream - -i " + dir +
                                 "/in.slf > " + dir + "/out.slf");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(json::parse(r.err.substr(r.err.find('{')))["pairs"] == kFrames); // the summary went to stderr

    const auto count = [](const std::string& path, std::map<std::uint32_t, int>& types,
                          std::vector<Metric>& metrics) {
        const int fd = ::open(path.c_str(), O_RDONLY);
        Reader reader(fd);
        while (const Record* rec = reader.next()) {
            ++types[rec->header.type];
            if (rec->type() == RecordType::Metric) metrics.push_back(decode<Metric>(*rec));
        }
        CHECK(reader.complete());
        ::close(fd);
    };
    std::map<std::uint32_t, int> in_types, out_types;
    std::vector<Metric> none, metrics;
    count(dir + "/in.slf", in_types, none);
    count(dir + "/out.slf", out_types, metrics);
    for (const auto& [type, n] : in_types)
        CHECK(out_types[type] == n + (type == std::uint32_t(RecordType::Provenance)));
    REQUIRE(metrics.size() == kFrames);
    CHECK(metrics[3].values[0].first == "ape");
    CHECK(metrics[3].values[0].second == doctest::Approx(0.1));
    CHECK(metrics[3].values[1].first == "rpe");
    CHECK(metrics[3].values.back().first == "compute_ms");
    CHECK(metrics[3].values.back().second == doctest::Approx(4));
}

TEST_CASE("a truncated stream: exit 3, and every good record still forwarded") {
    const std::string dir = test::temp_dir();
    write_test_stream(dir + "/cut.slf", false);
    const test::Run r = test::sh(test::bin("slam-eval") + " --align none --emit-stream " + dir +
                                 "/out.slf -i " + dir + "/cut.slf");
    CHECK(r.exit_code == 3);
    CHECK(r.err.find("slam-eval: error: ") == 0);
    const int fd = ::open((dir + "/out.slf").c_str(), O_RDONLY);
    Reader reader(fd);
    int poses = 0;
    try {
        while (const Record* rec = reader.next())
            poses += rec->type() == RecordType::EstimatedPose;
    } catch (const StreamError&) {
    }
    ::close(fd);
    CHECK(poses == kFrames);
}

TEST_CASE("a run too short to evaluate still reports its failure and forwards a complete stream") {
    const std::string dir = test::temp_dir();
    frames_written = 2; // two poses: too few for an se3 alignment
    write_test_stream(dir + "/short.slf", true);
    frames_written = kFrames;
    const test::Run r = test::sh(test::bin("slam-eval") + " --json --fail-time 0.0015 --emit-stream " + dir +
                                 "/out.slf -i " + dir + "/short.slf");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("warning: no trajectory metrics: too few pairs for an alignment: 2 (need 3)") !=
          std::string::npos);
    const json j = json::parse(r.out);
    CHECK_FALSE(j.contains("ape"));
    CHECK(j["failure"]["first_frame"] == 1); // frame 1 took 2 ms
    const int fd = ::open((dir + "/out.slf").c_str(), O_RDONLY);
    Reader reader(fd);
    int metrics = 0;
    while (const Record* rec = reader.next())
        metrics += rec->type() == RecordType::Metric;
    CHECK(reader.complete());
    CHECK(metrics == 2);
    ::close(fd);
}

TEST_CASE(
    "stream mode: a slightly non-unit quaternion is normalised with a warning, a wrong one is an error") {
    const std::string dir = test::temp_dir();
    frame5_qw = 1.05;
    write_test_stream(dir + "/near.slf", true);
    frame5_qw = 2;
    write_test_stream(dir + "/bad.slf", true);
    frame5_qw = 1;
    const test::Run near = test::sh(test::bin("slam-eval") + " --json --align none -i " + dir + "/near.slf");
    INFO(near.err);
    REQUIRE(near.exit_code == 0);
    CHECK(near.err.find("warning: 1 poses had a quaternion of norm off 1 by more than 1e-3: normalised") !=
          std::string::npos);
    CHECK(json::parse(near.out)["ape"]["rot_deg"]["max"].get<double>() < 1e-9); // normalised: no rotation
    const test::Run bad = test::sh(test::bin("slam-eval") + " --json --align none -i " + dir + "/bad.slf");
    CHECK(bad.exit_code == 1);
    CHECK(bad.err.find("slam-eval: error: estimated pose at byte ") == 0);
    CHECK(bad.err.find(": quaternion norm 2.000000 is not 1") != std::string::npos);
}

TEST_CASE("stream mode: --poses picks the final (optimised) or the online estimates") {
    const std::string dir = test::temp_dir();
    with_final = true;
    write_test_stream(dir + "/final.slf", true);
    with_final = false;
    write_test_stream(dir + "/online.slf", true);
    const auto eval = [&](const std::string& args, const std::string& file) {
        return test::sh(test::bin("slam-eval") + " --json --align none " + args + " -i " + dir + "/" + file);
    };
    const auto ape = [](const test::Run& r) {
        return json::parse(r.out)["ape"]["trans"]["rmse"].get<double>();
    };
    // Online estimates 0.1 m beside the truth, final ones 0.3 m: the figure says which were evaluated.
    const test::Run automatic = eval("", "final.slf"), online = eval("--poses online", "final.slf"),
                    final = eval("--poses final", "final.slf");
    REQUIRE(automatic.exit_code == 0);
    REQUIRE(online.exit_code == 0);
    REQUIRE(final.exit_code == 0);
    CHECK(ape(automatic) == doctest::Approx(0.3));
    CHECK(automatic.err.find("evaluating the 10 final (optimised) estimates") != std::string::npos);
    CHECK(ape(final) == doctest::Approx(0.3));
    CHECK(ape(online) == doctest::Approx(0.1));
    CHECK(online.err.find("evaluating the 10 online estimates (the 10 final ones left out)") !=
          std::string::npos);
    CHECK(ape(eval("--poses online", "online.slf")) == doctest::Approx(0.1));

    const test::Run none = eval("--poses final", "online.slf");
    CHECK(none.exit_code == 2);
    CHECK(none.err == "slam-eval: error: the stream has no final estimates (--poses final)\n");
    const test::Run bad = eval("--poses best", "final.slf");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err == "slam-eval: error: --poses 'best': expected auto, online or final\n");
}

TEST_CASE("stream mode: --t-offset (by time), --t-start, --project-to-plane; settings in the JSON") {
    const std::string dir = test::temp_dir();
    write_test_stream(dir + "/in.slf", true);
    const auto run = [&](const std::string& args) {
        const test::Run r = test::sh(test::bin("slam-eval") + " --json --no-input-metrics --align none " +
                                     args + " -i " + dir + "/in.slf");
        INFO(args << "\n" << r.err);
        REQUIRE(r.exit_code == 0);
        return json::parse(r.out);
    };
    // The estimate of frame f (x = f, y = 0.1) at 1.0 + 0.1 f s, moved 0.1 s on, meets the ground truth of
    // frame f + 1 (x = f + 1): 9 pairs at sqrt(1.01) m.
    const json shifted = run("--associate nearest --max-dt 0.01 --t-offset 0.1");
    CHECK(shifted["pairs"] == kFrames - 1);
    CHECK(shifted["ape"]["trans"]["min"].get<double>() == doctest::Approx(std::sqrt(1.01)).epsilon(1e-12));
    CHECK(shifted["ape"]["trans"]["max"].get<double>() == doctest::Approx(std::sqrt(1.01)).epsilon(1e-12));
    CHECK(shifted["settings"]["t_offset"].get<double>() == doctest::Approx(0.1));
    CHECK(shifted["settings"]["association"] == "nearest");
    // From 1.25 s (absolute): frames 3..9 (by frame id; the ground truth re-stamped at the estimates').
    const json window = run("--t-start 1.25");
    CHECK(window["pairs"] == 7);
    CHECK(window["settings"]["t_start"] == "1.250000000");
    CHECK(window["settings"]["t_end"].is_null());
    // Onto xz the 0.1 m sideways offset (y) vanishes.
    const json xz = run("--project-to-plane xz");
    CHECK(xz["ape"]["trans"]["max"].get<double>() < 1e-12);
    CHECK(xz["settings"]["plane"] == "xz");
    CHECK(run("")["settings"]["plane"].is_null());
    const test::Run frame = test::sh(test::bin("slam-eval") + " --t-offset 0.1 -i " + dir + "/in.slf");
    CHECK(frame.exit_code == 2);
    CHECK(frame.err.find("slam-eval: error: --t-offset needs association by time") == 0);
}
