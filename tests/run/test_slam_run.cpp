// slam-run end to end: the oracle, the baseline, the same poses through an adapter, parameters,
// frame selection, timing that leaves out a slow upstream, and frames too big for any pipe buffer.
#include "run_support.hpp"
#include "sample_streams.hpp"

#include <algorithm>
#include <doctest/doctest.h>

using namespace slamfuse;
using stream::RecordType;

namespace {

std::string run_cmd(const std::string& args, const std::string& in, const std::string& out) {
    return test::bin("slam-run") + " " + args + " < '" + in + "' > '" + out + "'";
}

/// The online (non-final) estimated poses of an output, by frame.
std::vector<std::pair<std::uint64_t, stream::PoseRecord>> poses(const test::Output& o, bool final = false) {
    std::vector<std::pair<std::uint64_t, stream::PoseRecord>> found;
    for (const test::Rec* r : o.of(RecordType::EstimatedPose)) {
        const auto p = r->as<stream::PoseRecord>();
        if (((p.flags & stream::kPoseFinal) != 0) == final) found.emplace_back(r->header.frame_id, p);
    }
    return found;
}

} // namespace

TEST_CASE("slam-run gt: the estimate is the ground truth, bit for bit, with a timing per frame") {
    const std::string in = test::sample_file(6), out = test::temp_dir() + "/gt.slf";
    const test::Run r = test::sh(run_cmd("gt", in, out));
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const test::Output o = test::read_output(out);
    REQUIRE(o.complete);
    const auto sensors = o.of(RecordType::SensorInfo);
    const auto estimate = sensors.back()->as<stream::SensorInfo>();
    CHECK(estimate.kind == stream::SensorKind::Estimate);
    CHECK(estimate.id == 5); // the sample's sensors are 0..4
    CHECK(estimate.algorithm == "gt");
    CHECK(estimate.extra.empty());
    const auto est = poses(o);
    REQUIRE(est.size() == 6);
    for (std::uint32_t f = 0; f < 6; ++f) {
        CHECK(est[f].first == f);
        CHECK(est[f].second.pose == test::sample_pose(f)); // exact: error 0
        CHECK(est[f].second.flags == 0);
    }
    CHECK(poses(o, true).empty());
    const auto timings = o.of(RecordType::Timing);
    REQUIRE(timings.size() == 6);
    for (std::uint32_t f = 0; f < 6; ++f) {
        CHECK(timings[f]->header.frame_id == f);
        CHECK(timings[f]->header.sensor_id == 5);
        const auto t = timings[f]->as<stream::Timing>();
        CHECK(t.wall_ns >= 0);
        CHECK(t.wall_ns < 1'000'000'000); // a sanity bound only: the machine may be loaded
        CHECK(t.transport_ns == 0);       // in-process
        CHECK(t.peak_rss_bytes > 1'000'000);
    }
    // Every input record is forwarded: 7 + 5 per frame, plus provenance, estimate sensor, 6 poses, 6 timings.
    CHECK(o.records.size() == test::sample_records({.frames = 6}) + 1 + 1 + 6 + 6);
}

TEST_CASE("slam-run null: no poses, one timing per frame, nothing of the input lost") {
    const std::string in = test::sample_file(4), out = test::temp_dir() + "/null.slf";
    REQUIRE(test::sh(run_cmd("null", in, out)).exit_code == 0);
    const test::Output o = test::read_output(out);
    REQUIRE(o.complete);
    CHECK(o.of(RecordType::EstimatedPose).empty());
    CHECK(o.of(RecordType::Timing).size() == 4);
    CHECK(o.of(RecordType::Image).size() == 4);
    CHECK(o.of(RecordType::PointCloud).size() == 4);
}

TEST_CASE("slam-run: the same poses in-process and through --exec slam-adapter") {
    const std::string in = test::sample_file(8), dir = test::temp_dir();
    const std::string adapter = test::bin("slam-adapter");
    REQUIRE(test::sh(run_cmd("gt --param final=true", in, dir + "/a.slf")).exit_code == 0);
    const test::Run r =
        test::sh(run_cmd("gt --param final=true --exec '" + adapter + "'", in, dir + "/b.slf"));
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    // The adapter may also be told its algorithm itself, with slam-run naming none.
    REQUIRE(
        test::sh(run_cmd("--param final=true --exec '" + adapter + " gt'", in, dir + "/c.slf")).exit_code ==
        0);
    const test::Output a = test::read_output(dir + "/a.slf"), b = test::read_output(dir + "/b.slf"),
                       c = test::read_output(dir + "/c.slf");
    REQUIRE(b.complete);
    REQUIRE(c.complete);
    CHECK(poses(a) == poses(b));
    CHECK(poses(a) == poses(c));
    CHECK(poses(a, true) == poses(b, true));
    REQUIRE(poses(b, true).size() == 8);
    CHECK(poses(b, true)[3].second.pose == test::sample_pose(3));
    CHECK(b.of(RecordType::Timing).size() == 8);
    CHECK(b.of(RecordType::SensorInfo).back()->as<stream::SensorInfo>().extra.at("param.final") == "true");
    for (const test::Rec* t : b.of(RecordType::Timing))
        CHECK(t->as<stream::Timing>().transport_ns > 0);
}

TEST_CASE("slam-run: --config, --param over it, --max-frames and --from-frame") {
    const std::string in = test::sample_file(6), dir = test::temp_dir();
    const std::string cfg = dir + "/cfg.json", text = R"({"final": true})";
    test::write_file(cfg, {reinterpret_cast<const std::byte*>(text.data()),
                           reinterpret_cast<const std::byte*>(text.data()) + text.size()});
    REQUIRE(test::sh(run_cmd("gt --config '" + cfg + "'", in, dir + "/a.slf")).exit_code == 0);
    CHECK(poses(test::read_output(dir + "/a.slf"), true).size() == 6);
    REQUIRE(
        test::sh(run_cmd("gt --config '" + cfg + "' --param final=false", in, dir + "/b.slf")).exit_code ==
        0);
    CHECK(poses(test::read_output(dir + "/b.slf"), true).empty());

    REQUIRE(test::sh(run_cmd("gt --max-frames 2", in, dir + "/c.slf")).exit_code == 0);
    const test::Output c = test::read_output(dir + "/c.slf");
    REQUIRE(poses(c).size() == 2);
    CHECK(poses(c)[1].first == 1);
    CHECK(c.of(RecordType::GroundTruthPose).size() == 6); // the rest is still forwarded

    REQUIRE(test::sh(run_cmd("gt --from-frame 4", in, dir + "/d.slf")).exit_code == 0);
    const auto d = poses(test::read_output(dir + "/d.slf"));
    REQUIRE(d.size() == 2);
    CHECK(d[0].first == 4);
    CHECK(d[1].first == 5);
}

TEST_CASE("slam-run: usage errors are one clear line with exit 2") {
    const std::string in = test::sample_file(2), out = test::temp_dir() + "/x.slf";
    test::Run r = test::sh(run_cmd("gt --param nope=1", in, out));
    CHECK(r.exit_code == 2);
    CHECK(r.err == "slam-run: error: algorithm 'gt' has no parameter 'nope' (it has: final)\n");
    r = test::sh(run_cmd("orbslam9", in, out));
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("unknown algorithm 'orbslam9'") != std::string::npos);
    r = test::sh(run_cmd("", in, out));
    CHECK(r.exit_code == 2);
    // Through an adapter the adapter refuses, and slam-run says why.
    r = test::sh(run_cmd("gt --param nope=1 --exec " + test::bin("slam-adapter"), in, out));
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("slam-run: error: did not start: algorithm 'gt' has no parameter 'nope'") !=
          std::string::npos);
    r = test::sh(test::bin("slam-run") + " --list");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("gt: echoes") != std::string::npos);
    CHECK(r.out.find("null: consumes") != std::string::npos);
}

TEST_CASE("slam-run: a rate-limited upstream leaves the recorded compute times unchanged") {
    // gt's work per frame is microseconds; the throttle holds every frame back by tens of milliseconds.
    // Timing that counted waiting for input would show those milliseconds; it must not.
    const std::string in = test::sample_file(10), dir = test::temp_dir();
    const std::string throttle = "python3 -c 'import sys,time\n"
                                 "i=sys.stdin.buffer; o=sys.stdout.buffer\n"
                                 "while True:\n"
                                 "  b=i.read(512)\n"
                                 "  if not b: break\n"
                                 "  o.write(b); o.flush(); time.sleep(0.01)'";
    for (const std::string& exec : {std::string(), " --exec " + test::bin("slam-adapter")}) {
        const test::Run r = test::sh(throttle + " < '" + in + "' | " + test::bin("slam-run") + " gt" + exec +
                                     " > '" + dir + "/slow.slf'");
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        REQUIRE(test::sh(run_cmd("gt" + exec, in, dir + "/fast.slf")).exit_code == 0);
        for (const char* name : {"slow", "fast"}) {
            const test::Output o = test::read_output(dir + "/" + std::string(name) + ".slf");
            REQUIRE(o.of(RecordType::Timing).size() == 10);
            std::vector<std::int64_t> wall, transport;
            for (const test::Rec* t : o.of(RecordType::Timing)) {
                wall.push_back(t->as<stream::Timing>().wall_ns);
                transport.push_back(t->as<stream::Timing>().transport_ns);
            }
            // Medians, so that a loaded machine's occasional preemption cannot fail the test; the
            // throttle's hold-up is over 10 ms on every frame, far above both bounds.
            std::sort(wall.begin(), wall.end());
            std::sort(transport.begin(), transport.end());
            CHECK(wall[5] < 2'000'000);
            CHECK(transport[5] < 5'000'000); // neither is waiting for input counted as transport
        }
    }
}

TEST_CASE("slam-run: frames far bigger than a pipe buffer pass through an adapter without deadlock") {
    // 3000 x 2000 mono and 16-bit depth images: about 18 MB a frame, 18 times a 1 MiB pipe.
    const std::string in = test::sample_file(3, 3000, 2000), out = test::temp_dir() + "/big.slf";
    const test::Run r =
        test::sh("timeout 60 " + run_cmd("null --exec " + test::bin("slam-adapter"), in, out));
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const test::Output o = test::read_output(out);
    CHECK(o.complete);
    CHECK(o.of(RecordType::Timing).size() == 3);
}
