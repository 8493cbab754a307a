// slam-run when the algorithm fails: crashes, hangs, throws, restarts; adapters that are not adapters,
// speak another protocol version or cannot run; docker that is missing or not running.
#include "run_support.hpp"
#include "sample_streams.hpp"

#include "run/protocol.hpp"
#include "stream/writer.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <unistd.h>

using namespace slamfuse;
using stream::RecordType;

namespace {

struct Result {
    test::Run run;
    test::Output out;
};

Result run_fault(const std::string& args, std::uint32_t frames = 6) {
    const std::string in = test::sample_file(frames), out = test::temp_dir() + "/out.slf";
    Result r;
    r.run = test::sh("timeout 60 " + test::bin("slam-run") + " " + args + " < '" + in + "' > '" + out + "'");
    r.out = test::read_output(out);
    return r;
}

std::vector<std::uint64_t> pose_frames(const test::Output& o) {
    std::vector<std::uint64_t> frames;
    for (const test::Rec* r : o.of(RecordType::EstimatedPose))
        frames.push_back(r->header.frame_id);
    return frames;
}

std::string fault(const std::string& mode, int at = 2) {
    return "--exec " + test::bin("fault-adapter") + " --param mode=" + mode +
           " --param at=" + std::to_string(at);
}

} // namespace

TEST_CASE("failures: an adapter killed by a signal leaves an event, its poses so far and a complete stream") {
    const Result r = run_fault(fault("segv"));
    CHECK(r.run.exit_code == 4);
    CHECK(r.run.err.find("slam-run: error: the algorithm failed 1 time(s)") == 0);
    CHECK(r.run.err.find("frame 2: adapter killed by signal 11 (SIGSEGV)") != std::string::npos);
    REQUIRE(r.out.complete);
    CHECK(pose_frames(r.out) == std::vector<std::uint64_t>{0, 1});
    const auto events = r.out.of(RecordType::Event);
    REQUIRE(events.size() == 1);
    CHECK(events[0]->header.frame_id == 2);
    const auto e = events[0]->as<stream::Event>();
    CHECK(e.kind == stream::EventKind::Crashed);
    CHECK(e.message.find("frame 2: adapter killed by signal 11 (SIGSEGV)") == 0);
    CHECK(r.out.of(RecordType::GroundTruthPose).size() == 6); // every input record still goes on
    CHECK(r.out.of(RecordType::Image).size() == 6);
}

TEST_CASE("failures: a non-zero exit and an exception are reported with their cause") {
    Result r = run_fault(fault("exit", 3));
    CHECK(r.run.exit_code == 4);
    REQUIRE(r.out.complete);
    CHECK(pose_frames(r.out) == std::vector<std::uint64_t>{0, 1, 2});
    CHECK(r.out.of(RecordType::Event).at(0)->as<stream::Event>().message.find("exited with status 7") !=
          std::string::npos);

    r = run_fault(fault("throw", 1));
    CHECK(r.run.exit_code == 4);
    REQUIRE(r.out.complete);
    const auto e = r.out.of(RecordType::Event).at(0)->as<stream::Event>();
    CHECK(e.kind == stream::EventKind::Error);
    CHECK(e.message.find("fault: lost its map") != std::string::npos);
}

TEST_CASE("failures: --frame-timeout ends a hung adapter and records it") {
    const Result r = run_fault(fault("hang", 1) + " --frame-timeout 0.5");
    CHECK(r.run.exit_code == 4);
    REQUIRE(r.out.complete);
    CHECK(pose_frames(r.out) == std::vector<std::uint64_t>{0});
    const auto e = r.out.of(RecordType::Event).at(0)->as<stream::Event>();
    CHECK(e.kind == stream::EventKind::Timeout);
    CHECK(e.message.find("frame 1: no answer within 0.5") == 0);
}

TEST_CASE("failures: --restart-on-failure starts again at the next frame") {
    const Result r = run_fault(fault("segv", 2) + " --restart-on-failure");
    CHECK(r.run.exit_code == 4); // it did fail once
    CHECK(r.run.err.find("(1 restart(s))") != std::string::npos);
    REQUIRE(r.out.complete);
    // The fresh instance fails at frame 2 again only if it sees it: it starts at frame 3.
    CHECK(pose_frames(r.out) == std::vector<std::uint64_t>{0, 1, 3, 4, 5});
    const auto events = r.out.of(RecordType::Event);
    REQUIRE(events.size() == 2);
    CHECK(events[0]->as<stream::Event>().kind == stream::EventKind::Crashed);
    CHECK(events[1]->as<stream::Event>().kind == stream::EventKind::Restarted);
    CHECK(events[1]->header.frame_id == 3);
}

TEST_CASE("failures: an in-process algorithm that refuses the stream") {
    // gt needs a ground-truth sensor; a stream without one is refused with the reason.
    const std::string in = test::sample_file(2), dir = test::temp_dir();
    const std::string no_gt = dir + "/nogt.slf", out = dir + "/out.slf";
    REQUIRE(test::sh(test::bin("slam-run") + " null < '" + in + "' > '" + dir + "/x.slf'").exit_code == 0);
    const test::Run r = test::sh(test::bin("slam-run") + " gt --exec '" + test::bin("slam-adapter") +
                                 " null' < '" + in + "' > '" + out + "'");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("this adapter serves 'null', not 'gt'") != std::string::npos);
}

TEST_CASE("failures: programs that are no adapter, or speak another version, or cannot run") {
    Result r = run_fault("gt --exec 'cat'");
    CHECK(r.run.exit_code == 5);
    CHECK(r.run.err.find("adapter 'cat': the adapter is not a slamfuse adapter") != std::string::npos);

    r = run_fault("gt --exec '" + test::bin("fault-adapter") + " --speak-version 9'");
    CHECK(r.run.exit_code == 5);
    CHECK(r.run.err.find("the adapter speaks adapter protocol version 9, this build speaks 1") !=
          std::string::npos);

    r = run_fault("gt --exec '" + test::bin("fault-adapter") + " --not-a-stream'");
    CHECK(r.run.exit_code == 5);
    CHECK(r.run.err.find("did not start") != std::string::npos);

    r = run_fault("gt --exec /nonexistent/adapter");
    CHECK(r.run.exit_code == 5);
    CHECK(r.run.err.find("adapter '/nonexistent/adapter' cannot run") != std::string::npos);
}

TEST_CASE("failures: docker that is missing or whose daemon is not running") {
    Result r = run_fault("gt --container box", 2);
    (void)r;
    // The run did not start, and the output is still a complete stream (the input and why).
    const std::string in = test::sample_file(2), out = test::temp_dir() + "/out.slf";
    const std::string io = " < '" + in + "' > '" + out + "'";
    r.run =
        test::sh("SLAMFUSE_DOCKER=/nonexistent/docker " + test::bin("slam-run") + " gt --container box" + io);
    CHECK(r.run.exit_code == 5);
    CHECK(r.run.err.find(
              "slam-run: error: did not start: cannot run the docker client '/nonexistent/docker'") == 0);
    r.out = test::read_output(out);
    CHECK(r.out.complete);
    CHECK(r.out.of(RecordType::GroundTruthPose).size() == 2);
    REQUIRE(r.out.of(RecordType::Event).size() == 1);
    CHECK(r.out.of(RecordType::Event)[0]->as<stream::Event>().message.find(
              "did not start: cannot run the docker client") == 0);
    // A docker client that cannot reach a daemon: a fake one that answers the way the real one does.
    const std::string fake = test::temp_dir() + "/docker";
    const std::string text =
        "#!/bin/sh\necho 'Cannot connect to the Docker daemon at unix:///x.sock. Is the docker "
        "daemon running?' >&2\nexit 1\n";
    test::write_file(fake, {reinterpret_cast<const std::byte*>(text.data()),
                            reinterpret_cast<const std::byte*>(text.data()) + text.size()});
    for (const char* target : {"--container box", "--image img"}) {
        r.run = test::sh("chmod +x " + fake + " && SLAMFUSE_DOCKER=" + fake + " DOCKER_HOST=unix:///x.sock " +
                         test::bin("slam-run") + " gt " + std::string(target) + io);
        CHECK(r.run.exit_code == 5);
        CHECK(r.run.err ==
              "slam-run: error: did not start: the docker daemon is not running or not reachable at "
              "DOCKER_HOST=unix:///x.sock: Cannot connect to the Docker daemon at unix:///x.sock. Is "
              "the docker daemon running?; the output stream is complete\n");
        CHECK(test::read_output(out).complete);
    }
}

TEST_CASE("failures: an adapter whose input closes while it is busy with a frame ends itself") {
    // What a killed `docker exec` client leaves behind: the process in the container loses its input.
    // A driver's stream by hand: the request (fault, hang at frame 0), ground truth, one pose; then the
    // writer goes away a second later with the algorithm hung inside that frame.
    const std::string path = test::temp_dir() + "/driver.slf";
    {
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        REQUIRE(fd >= 0);
        stream::Writer w(fd);
        w.write(run::encode_request({.algorithm = "fault", .params = {{"mode", "hang"}, {"at", "0"}}}));
        stream::SensorInfo gt;
        gt.id = 4;
        gt.kind = stream::SensorKind::GroundTruth;
        gt.name = "gt";
        w.write(gt);
        w.write(RecordType::GroundTruthPose, {4, 0, 0},
                stream::encode(stream::PoseRecord{test::sample_pose(0), 0}));
        w.flush();
        ::close(fd);
    }
    const test::Run r = test::sh("{ cat '" + path + "'; sleep 1; } | timeout 30 " +
                                 test::bin("fault-adapter") + " > /dev/null");
    CHECK(r.exit_code == 4); // not 124: the timeout did not have to end it
    CHECK(r.err == "slam-adapter: error: slam-run went away (the input closed) during frame 0\n");
}
