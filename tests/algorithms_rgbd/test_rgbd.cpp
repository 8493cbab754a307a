// rgbd-odometry and kinfu end to end: slam-convert | slam-run | slam-eval on TUM fr3/teddy and a synthetic
// RGB-D sequence, checked against the datasets' own ground truth (motion capture; the generator's exact
// poses); damaged copies of teddy (black, saturated and textureless images, empty or missing depth) that
// must be reported lost and never crash; unusable sensor descriptions and parameters that must be refused
// with one clear line.
#include "rewrite.hpp"
#include "run_output.hpp"
#include "support.hpp"

#include "stream/writer.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <set>

using namespace slamfuse;
using namespace slamfuse::test;

namespace {

const std::string& teddy_stream() {
    static const std::string path = [] {
        const std::string p = temp_dir() + "/teddy.slam";
        const Run r = sh(bin("slam-convert") + " tum '" + data_dir("tum/rgbd_dataset_freiburg3_teddy") +
                         "' > '" + p + "'");
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        return p;
    }();
    return path;
}

/// slam-run ALGORITHM ARGS over `stream`; the output file.
std::string run_algorithm(const std::string& stream, const std::string& args, const std::string& tag) {
    const std::string out = stream + "." + tag + ".out.slam";
    const Run r = sh(bin("slam-run") + " " + args + " < '" + stream + "' > '" + out + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return out;
}

nlohmann::json evaluate(const std::string& run_output) {
    const Run r = sh(bin("slam-eval") + " --json --align se3 < '" + run_output + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return nlohmann::json::parse(r.out);
}

double ate(const nlohmann::json& j) {
    return j["ape"]["trans"]["rmse"].get<double>();
}

int count_events(const nlohmann::json& j, const std::string& kind) {
    int n = 0;
    for (const auto& e : j["events"])
        n += e["kind"] == kind;
    return n;
}

/// What one image or depth record becomes: false drops it.
using Edit =
    std::function<bool(stream::RecordType type, std::uint64_t frame, std::vector<std::uint8_t>& pixels)>;

/// Copies the first `frames` frames of `in` to `out`, letting `edit` change the pixels of image and depth
/// records, and `sensor` change sensor descriptions.
void rewrite(const std::string& in, const std::string& out, std::uint64_t frames, const Edit& edit,
             const std::function<void(stream::SensorInfo&)>& sensor = {}) {
    rewrite_stream(in, out, [&](const stream::Record& r, stream::Writer& writer) {
        const stream::RecordType type = r.type();
        if (r.header.frame_id != stream::kNoFrame && r.header.frame_id >= frames) return true; // dropped
        if (type == stream::RecordType::SensorInfo && sensor) {
            stream::SensorInfo info = stream::decode<stream::SensorInfo>(r);
            sensor(info);
            writer.write(info);
            return true;
        }
        if (type != stream::RecordType::Image && type != stream::RecordType::Depth) return false;
        stream::Image image = stream::decode<stream::Image>(r);
        std::vector<std::uint8_t> pixels(image.data, image.data + image.data_size());
        if (!edit(type, r.header.frame_id, pixels)) return true;
        image.data = pixels.data();
        writer.write(type, r.meta(), stream::encode(image));
        return true;
    });
}

bool keep(stream::RecordType, std::uint64_t, std::vector<std::uint8_t>&) {
    return true;
}

bool has(const RunOutput& a, std::uint64_t frame, stream::EventKind kind) {
    const auto it = a.events.find(frame);
    if (it == a.events.end()) return false;
    for (auto k : it->second)
        if (k == kind) return true;
    return false;
}

/// Teddy's first 30 frames with frames 10-14 damaged: black, saturated, textureless grey image, all-zero
/// depth, depth record missing.
const std::string& damaged_teddy() {
    static const std::string path = [] {
        const std::string p = temp_dir() + "/teddy_damaged.slam";
        rewrite(teddy_stream(), p, 30,
                [](stream::RecordType type, std::uint64_t f, std::vector<std::uint8_t>& px) {
                    const bool image = type == stream::RecordType::Image;
                    if (image && f == 10) std::fill(px.begin(), px.end(), 0);
                    if (image && f == 11) std::fill(px.begin(), px.end(), 255);
                    if (image && f == 12) std::fill(px.begin(), px.end(), 128);
                    if (!image && f == 13) std::fill(px.begin(), px.end(), 0);
                    return !(!image && f == 14);
                });
        return p;
    }();
    return path;
}

} // namespace

TEST_CASE("rgbd-odometry meets the issue's ATE target on TUM fr3/teddy, photometric and ICP") {
    // The target is 5 cm after SE(3) alignment against the motion-capture ground truth. The slice has
    // 157 frames; the first has no ground truth within 10 ms. (rgbd-icp, three times slower, is measured by
    // scripts/bench-rgbd.sh.)
    for (const std::string method : {"rgbd", "icp"}) {
        CAPTURE(method);
        const nlohmann::json j =
            evaluate(run_algorithm(teddy_stream(), "rgbd-odometry --param method=" + method, method));
        MESSAGE("rgbd-odometry " << method << " ATE se3 " << ate(j) << " m over " << j["pairs"] << " frames");
        CHECK(j["pairs"].get<int>() >= 150);
        CHECK(ate(j) <= 0.03);
        CHECK(count_events(j, "tracking-lost") == 0);
        // About 1.9 m and 100 degrees of camera motion with a keyframe every 10 cm or 8 degrees.
        CHECK(count_events(j, "keyframe") >= 15);
        CHECK(count_events(j, "initialised") == 1);
    }
}

TEST_CASE("rgbd-odometry tracks a clean synthetic RGB-D sequence without losing a frame") {
    const std::string syn = temp_dir() + "/synthetic.slam";
    const Run r = sh(bin("slam-convert") +
                     " synthetic --sensors rgbd --frames 300 --speed 1 --rate 30 --size 10 > '" + syn + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    // 10 m of a 10 m radius loop at 30 frames/s (default 4 m depth range: the near ground and objects).
    // The images are clean and the ground truth exact: every frame must be tracked (the photometric
    // alignment against the keyframe once fell into a wrong minimum at frame 47 and the frame was lost;
    // with point-sampled texture, frames 129-138 were lost), with an ATE under 0.5% of the path, and no
    // point further than 2% of it from the ground truth unaligned.
    const std::string out = run_algorithm(syn, "rgbd-odometry", "syn");
    const nlohmann::json j = evaluate(out);
    MESSAGE("rgbd-odometry synthetic ATE se3 " << ate(j) << " m over " << j["pairs"] << " frames");
    CHECK(j["pairs"].get<int>() == 300);
    CHECK(count_events(j, "tracking-lost") == 0);
    CHECK(count_events(j, "relocalised") == 0);
    CHECK(ate(j) <= 0.05);
    CHECK(count_events(j, "keyframe") >= 30); // a keyframe every 10 cm at most
    const Run origin = sh(bin("slam-eval") + " --json --align origin < '" + out + "'");
    REQUIRE(origin.exit_code == 0);
    const nlohmann::json unaligned = nlohmann::json::parse(origin.out);
    MESSAGE("largest distance from the ground truth, unaligned: " << unaligned["ape"]["trans"]["max"]
                                                                  << " m");
    CHECK(unaligned["ape"]["trans"]["max"].get<double>() <= 0.2);
}

TEST_CASE("kinfu tracks the first 30 frames of TUM fr3/teddy") {
    const std::string first = temp_dir() + "/teddy30.slam";
    rewrite(teddy_stream(), first, 30, keep);
    const nlohmann::json j = evaluate(run_algorithm(first, "kinfu", "kinfu"));
    MESSAGE("kinfu ATE se3 over 30 frames " << ate(j) << " m");
    CHECK(j["pairs"].get<int>() >= 29);
    CHECK(ate(j) <= 0.03);
    CHECK(count_events(j, "tracking-lost") == 0);
}

TEST_CASE("rgbd-odometry reports damaged frames lost and tracks on") {
    const std::string out = run_algorithm(damaged_teddy(), "rgbd-odometry", "damaged");
    const RunOutput a = read_run_output(out);
    CHECK(a.complete);
    for (std::uint64_t f = 10; f <= 13; ++f) {
        CAPTURE(f);
        CHECK_FALSE(a.poses.count(f));
        CHECK(has(a, f, stream::EventKind::TrackingLost));
    }
    CHECK_FALSE(a.poses.count(14));
    CHECK(has(a, 15, stream::EventKind::TrackingLost)); // frame 14's missing depth is noticed at 15
    CHECK(has(a, 15, stream::EventKind::Relocalised));
    CHECK(a.poses.size() == 25);
    const nlohmann::json j = evaluate(out);
    MESSAGE("rgbd-odometry ATE se3 on damaged teddy " << ate(j) << " m");
    CHECK(ate(j) <= 0.03);

    // With max_lost=3 the keyframe is dropped after frame 12; frame 15 starts afresh at the last pose.
    const RunOutput fresh =
        read_run_output(run_algorithm(damaged_teddy(), "rgbd-odometry --param max_lost=3", "fresh"));
    CHECK(fresh.complete);
    CHECK(has(fresh, 15, stream::EventKind::Initialised));
    CHECK(has(fresh, 15, stream::EventKind::Keyframe));
    CHECK_FALSE(has(fresh, 15, stream::EventKind::Relocalised));
    CHECK(fresh.poses.size() == 25);
}

TEST_CASE("kinfu ignores image damage, reports missing depth lost") {
    const std::string out = run_algorithm(damaged_teddy(), "kinfu", "kinfu-damaged");
    const RunOutput a = read_run_output(out);
    CHECK(a.complete);
    for (std::uint64_t f : {10u, 11u, 12u}) // kinfu uses depth only
        CHECK(a.poses.count(f));
    CHECK_FALSE(a.poses.count(13));
    CHECK(has(a, 13, stream::EventKind::TrackingLost));
    CHECK_FALSE(a.poses.count(14));
    CHECK(has(a, 15, stream::EventKind::Relocalised));
    CHECK(a.poses.size() == 28);
}

TEST_CASE("unusable sensor descriptions are refused with one line") {
    const std::string first = temp_dir() + "/teddy5.slam";
    rewrite(teddy_stream(), first, 5, keep);
    struct Case {
        const char* what;
        std::function<void(stream::SensorInfo&)> edit;
        const char* message;
    };
    const std::vector<Case> cases = {
        {"fisheye model",
         [](stream::SensorInfo& s) {
             if (s.kind == stream::SensorKind::Camera) s.camera_model = "kannala-brandt";
         },
         "need a pinhole camera"},
        {"zero focal length",
         [](stream::SensorInfo& s) {
             if (s.kind == stream::SensorKind::Camera) s.intrinsics[0] = 0;
         },
         "intrinsics"},
        {"depth not registered",
         [](stream::SensorInfo& s) {
             if (s.kind == stream::SensorKind::Depth) s.members.clear();
         },
         "registered"},
        {"depth of another size",
         [](stream::SensorInfo& s) {
             if (s.kind == stream::SensorKind::Depth) s.width = 320;
         },
         "registered depth has the camera's size"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.what);
        const std::string bad = temp_dir() + "/bad.slam";
        rewrite(first, bad, 5, keep, c.edit);
        for (const char* algorithm : {"rgbd-odometry", "kinfu"}) {
            CAPTURE(algorithm);
            const Run r = sh(bin("slam-run") + " " + algorithm + " < '" + bad + "' > /dev/null");
            CHECK(r.exit_code != 0);
            CHECK(r.exit_code < 128); // not a signal
            CHECK(r.err.find(c.message) != std::string::npos);
            CHECK(r.err.find("slam-run: error: ") == 0);
        }
    }
}

TEST_CASE("bad parameters are usage errors") {
    const std::string first = temp_dir() + "/teddy2.slam";
    rewrite(teddy_stream(), first, 2, keep);
    const Run a = sh(bin("slam-run") + " rgbd-odometry --param method=sift < '" + first + "' > /dev/null");
    CHECK(a.exit_code == 2);
    CHECK(a.err.find("method = 'sift' is not one of rgbd, icp, fast-icp, rgbd-icp") != std::string::npos);
    const Run b = sh(bin("slam-run") + " kinfu --param trunc_dist=0.001 < '" + first + "' > /dev/null");
    CHECK(b.exit_code == 2);
    CHECK(b.err.find("trunc_dist must be at least two voxels") != std::string::npos);
}
