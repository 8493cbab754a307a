// slam-run when the algorithm never gets going: an adapter that exits, is killed or hangs before its
// handshake or in its set-up, a built-in whose set-up throws. Each ends at once (or at --start-timeout)
// with the exit status or signal and the adapter's last stderr lines, and still writes a complete stream
// holding every input record and the failure event.
#include "run_support.hpp"
#include "sample_streams.hpp"

#include "errors/errors.hpp"
#include "run/drive.hpp"
#include "stream/stage.hpp"
#include "stream/writer.hpp"

#include <chrono>
#include <doctest/doctest.h>
#include <fcntl.h>
#include <unistd.h>

using namespace slamfuse;
using stream::RecordType;

namespace {

constexpr std::uint32_t kFrames = 6;

struct Result {
    test::Run run;
    test::Output in, out;
    double seconds = 0;
    int info_exit = -1; // slam-convert info on the output
};

Result run_slam(const std::string& args) {
    const std::string in = test::sample_file(kFrames), out = test::temp_dir() + "/out.slf";
    Result r;
    const auto t0 = std::chrono::steady_clock::now();
    r.run = test::sh("timeout 60 " + test::bin("slam-run") + " " + args + " < '" + in + "' > '" + out + "'");
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.in = test::read_output(in);
    r.out = test::read_output(out);
    r.info_exit = test::sh(test::bin("slam-convert") + " info -i '" + out + "'").exit_code;
    return r;
}

/// The output is complete, holds every input record, and one more of slam-run's provenance, its estimate
/// sensor and the failure event, whose message it returns.
std::string check_complete_with_event(const Result& r) {
    CHECK(r.info_exit == 0);
    REQUIRE_MESSAGE(r.out.complete, r.out.error);
    CHECK(r.out.records.size() == r.in.records.size() + 3);
    for (RecordType type : {RecordType::Image, RecordType::Depth, RecordType::PointCloud, RecordType::Imu,
                            RecordType::GroundTruthPose})
        CHECK(r.out.of(type).size() == r.in.of(type).size());
    CHECK(r.out.of(RecordType::GroundTruthPose).size() == kFrames);
    CHECK(r.out.of(RecordType::EstimatedPose).empty());
    const auto events = r.out.of(RecordType::Event);
    REQUIRE(events.size() == 1);
    CHECK(events[0]->header.frame_id == stream::kNoFrame);
    const auto e = events[0]->as<stream::Event>();
    return e.message;
}

std::string error_line(const std::string& message) {
    return "slam-run: error: " + message + "; the output stream is complete\n";
}

} // namespace

TEST_CASE("start failures: a program that exits before its handshake, with its status") {
    for (const auto& [exec, label, status] :
         {std::tuple{"false", "'false'", "exited with status 1"},
          std::tuple{"sh -c \"exit 3\"", "'sh -c exit 3'", "exited with status 3"},
          std::tuple{"sh -c \"head -c 10 > /dev/null; exit 3\"", "'sh -c head -c 10 > /dev/null; exit 3'",
                     "exited with status 3"},
          std::tuple{"sh -c \"kill -SEGV $$\"", "'sh -c kill -SEGV $$'", "killed by signal 11 (SIGSEGV)"}}) {
        CAPTURE(exec);
        const Result r = run_slam(std::string("gt --exec '") + exec + "'");
        const std::string message =
            std::string("did not start: adapter ") + label + " " + status + " before its handshake";
        CHECK(r.run.exit_code == kCannotStart);
        CHECK(r.run.err == error_line(message));
        CHECK(check_complete_with_event(r) == message);
        CHECK(r.seconds < 10);
    }
}

TEST_CASE("start failures: what it wrote on stderr passes through and ends the message") {
    // What a container's entry program says when a library is missing.
    const Result r = run_slam("gt --exec 'sh -c \"echo starting >&2; echo algo: error while loading shared "
                              "libraries: libpangolin.so: cannot open shared object file >&2; exit 127\"'");
    CHECK(r.run.exit_code == kCannotStart);
    const std::string tail = "; its stderr: starting | algo: error while loading shared libraries: "
                             "libpangolin.so: cannot open shared object file";
    const std::string message = check_complete_with_event(r);
    CHECK(message.find("did not start: adapter 'sh -c echo starting") == 0);
    CHECK(message.find(" exited with status 127 before its handshake" + tail) != std::string::npos);
    CHECK(message.size() - message.rfind(tail) == tail.size()); // the tail ends it
    // Passed through as it came, then said once more in the error.
    CHECK(r.run.err.find("starting\nalgo: error while loading shared libraries") == 0);
    CHECK(r.run.err.find("slam-run: error: " + message + "; the output stream is complete\n") !=
          std::string::npos);
}

TEST_CASE("start failures: only the last 20 lines of its stderr are kept") {
    const Result r = run_slam("gt --exec 'sh -c \"seq 1 100 >&2; exit 2\"'");
    const std::string message = check_complete_with_event(r);
    std::string tail = "; its stderr: 81";
    for (int i = 82; i <= 100; ++i)
        tail += " | " + std::to_string(i);
    CHECK(message.size() - message.rfind(tail) == tail.size());
    CHECK(r.run.err.find("1\n2\n3\n") == 0); // all of it passed through
}

TEST_CASE("start failures: --start-timeout ends a program that hangs before its handshake") {
    const Result r = run_slam("gt --start-timeout 1 --exec 'sh -c \"echo loading the model >&2; sleep 30\"'");
    const std::string message = "did not start: adapter 'sh -c echo loading the model >&2; sleep 30' did not "
                                "answer within 1 s (--start-timeout); killed; its stderr: "
                                "loading the model";
    CHECK(r.run.exit_code == kCannotStart);
    CHECK(r.run.err == "loading the model\n" + error_line(message));
    CHECK(check_complete_with_event(r) == message);
    CHECK(r.seconds < 10);
}

TEST_CASE("start failures: an adapter whose algorithm's set-up throws or hangs") {
    const std::string fault = "fault --exec " + test::bin("fault-adapter");
    Result r = run_slam(fault + " --param mode=setup-throw");
    CHECK(r.run.exit_code == kAlgorithmFailed);
    std::string message = "did not start: fault: cannot open its vocabulary ORBvoc.txt";
    CHECK(check_complete_with_event(r) == message);
    CHECK(r.run.err.find(error_line(message)) != std::string::npos);
    CHECK(r.out.of(RecordType::Event).at(0)->as<stream::Event>().kind == stream::EventKind::Error);

    r = run_slam(fault + " --param mode=setup-hang --start-timeout 1");
    CHECK(r.run.exit_code == kCannotStart);
    message = check_complete_with_event(r);
    CHECK(message.find("did not start: adapter '") == 0);
    CHECK(message.find(" did not answer within 1 s (--start-timeout); killed") != std::string::npos);
    CHECK(r.seconds < 10);
}

TEST_CASE("start failures: an adapter that refuses the algorithm still leaves a complete stream") {
    const Result r = run_slam("gt --exec '" + test::bin("slam-adapter") + " null'");
    CHECK(r.run.exit_code == kUsage);
    const std::string message = "did not start: this adapter serves 'null', not 'gt'";
    CHECK(check_complete_with_event(r) == message);
    CHECK(r.run.err.find(error_line(message)) != std::string::npos);
}

namespace {

struct Broken final : algorithm::Algorithm {
    explicit Broken(bool init_throws) : init_throws_(init_throws) {}
    void init(const std::map<std::uint16_t, stream::SensorInfo>&) override {
        if (init_throws_) throw std::runtime_error("no camera calibration");
    }
    algorithm::Output process(const stream::Record&) override { return {}; }
    bool init_throws_;
};

/// An algorithm that fails while it is made (`where` = "make") or in init(), driven in this process.
const algorithm::AlgorithmInfo& broken(const std::string& where) {
    static const algorithm::AlgorithmInfo make_throws{
        .name = "broken",
        .summary = "throws while it is made",
        .sensors = {{stream::SensorKind::GroundTruth, true, "ground truth"}},
        .params = {},
        .make = [](const algorithm::ParamValues&) -> std::unique_ptr<algorithm::Algorithm> {
            throw std::runtime_error("cannot open its vocabulary");
        }};
    static const algorithm::AlgorithmInfo init_throws{
        .name = "broken",
        .summary = "throws in init",
        .sensors = {{stream::SensorKind::GroundTruth, true, "ground truth"}},
        .params = {},
        .make = [](const algorithm::ParamValues&) { return std::make_unique<Broken>(true); }};
    return where == "make" ? make_throws : init_throws;
}

struct InProcess {
    run::DriveSummary summary;
    test::Output in, out;
};

InProcess drive_in_process(const run::RunnerFactory& make) {
    InProcess r;
    const std::string in = test::sample_file(kFrames), out = test::temp_dir() + "/out.slf";
    {
        stream::Reader reader(::open(in.c_str(), O_RDONLY));
        stream::Writer writer(::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644));
        stream::StageOutput output(writer, {});
        r.summary = run::drive(reader, output, make, {});
    }
    r.in = test::read_output(in);
    r.out = test::read_output(out);
    return r;
}

} // namespace

TEST_CASE("start failures: in process, a built-in whose set-up throws, or whose init throws") {
    InProcess r = drive_in_process(
        [](const stream::StreamInfo&) { return run::make_local_runner(broken("make"), {}); });
    CHECK(r.summary.start_failure == "did not start: broken: cannot open its vocabulary");
    CHECK(r.summary.start_code == kAlgorithmFailed);
    CHECK(r.summary.frames == 0);
    REQUIRE(r.out.complete);
    CHECK(r.out.records.size() == r.in.records.size() + 3);
    auto events = r.out.of(RecordType::Event);
    REQUIRE(events.size() == 1);
    CHECK(events[0]->as<stream::Event>() ==
          stream::Event{stream::EventKind::Error, "did not start: broken: cannot open its vocabulary"});

    // init() runs with the first frame: that is a failure at frame 0, after which the run goes on.
    r = drive_in_process(
        [](const stream::StreamInfo&) { return run::make_local_runner(broken("init"), {}); });
    CHECK(r.summary.start_failure.empty());
    CHECK(r.summary.failures == 1);
    CHECK(r.summary.first_failure == "frame 0: broken: no camera calibration");
    REQUIRE(r.out.complete);
    CHECK(r.out.records.size() == r.in.records.size() + 3);
    events = r.out.of(RecordType::Event);
    REQUIRE(events.size() == 1);
    CHECK(events[0]->header.frame_id == 0);

    // A factory that cannot start its runner at all (docker not reachable, say): its own exit code.
    r = drive_in_process([](const stream::StreamInfo&) -> std::unique_ptr<run::Runner> {
        throw Failure("the docker daemon is not running", kCannotStart);
    });
    CHECK(r.summary.start_failure == "did not start: the docker daemon is not running");
    CHECK(r.summary.start_code == kCannotStart);
    REQUIRE(r.out.complete);
    CHECK(r.out.of(RecordType::GroundTruthPose).size() == kFrames);
}
