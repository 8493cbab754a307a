#include "run/adapter.hpp"

#include "errors/errors.hpp"
#include "run/fifo.hpp"
#include "run/input_watch.hpp"
#include "run/param_sources.hpp"
#include "run/protocol.hpp"
#include "run/runner.hpp"
#include "run/shm.hpp"
#include "stream/writer.hpp"

#include <optional>
#include <sys/stat.h>
#include <unistd.h>

namespace slamfuse::run {

namespace {

/// The algorithm to serve, and its parameters; a refusal is a UsageError.
const algorithm::AlgorithmInfo& choose(const std::string& fixed, const Request& request) {
    if (!fixed.empty() && !request.algorithm.empty() && fixed != request.algorithm)
        throw UsageError("this adapter serves '" + fixed + "', not '" + request.algorithm + "'");
    const std::string name = fixed.empty() ? request.algorithm : fixed;
    if (name.empty()) throw UsageError("no algorithm named: give slam-adapter ALGO or slam-run ALGO");
    return algorithm::require_algorithm(name);
}

/// A slot reference that cannot be resolved: the driver's stream is corrupt.
struct BadSlot : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The data record a slot reference stands for (its sensor must have been declared).
stream::Record resolve(const std::optional<ShmView>& shm, const stream::Record& ref) {
    if (!shm) throw BadSlot("bad shared-memory slot reference: no shared-memory file was agreed on");
    try {
        return shm->resolve(ref);
    } catch (const std::runtime_error& e) {
        throw BadSlot(e.what());
    }
}

void write_refusal(stream::Writer& out, const std::string& why) {
    out.write(stream::Event{stream::EventKind::Error, why});
    out.flush();
}

bool is_fifo(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode);
}

/// The rest of the session after the switch to the FIFOs: the driver's stream in, ours out (it begins
/// with the hello and the estimate sensor again: a stream declares what it holds, and it confirms the
/// switch).
struct FifoChannel {
    FileDescriptor down, up; // before the reader and writer: closed after the writer's last flush
    stream::Reader in;
    stream::Writer out;
    FifoChannel(const Request& request)
        : down{open_fifo_for_reading(request.fifo_down)}, up{open_fifo_for_writing(request.fifo_up)},
          in(down.fd, {.allow_mmap = false}), out(up.fd, {.payload_crc = false}) {
        in.next(); // the driver's stream info
    }
    /// The confirmation slam-run waits for before it goes on (it may close stdin from then on).
    void confirm(const Hello& hello, const stream::SensorInfo& estimate) {
        out.write(encode_hello(hello));
        out.write(estimate);
        out.flush();
    }
};

} // namespace

int serve(int in_fd, int out_fd, const std::string& algorithm) {
    stream::Reader in(in_fd, {.allow_mmap = false});
    stream::Writer out(out_fd, {.payload_crc = false});
    in.next(); // the stream info: the reader refuses anything else first
    Request request;
    std::string version_error;
    try {
        request = decode_request(in.info());
    } catch (const std::exception& e) {
        version_error = e.what();
    }

    const algorithm::AlgorithmInfo* info = nullptr;
    std::unique_ptr<Runner> runner;
    std::string refusal, setup_error; // a bad request; the algorithm's own set-up failing
    try {
        info = &choose(algorithm, request);
        const algorithm::ParamValues params =
            algorithm::resolve_params(info->params, request.params, info->name);
        try {
            runner = make_local_runner(*info, params, request.source);
        } catch (const AlgorithmFailure& e) {
            setup_error = e.what();
        }
    } catch (const std::exception& e) {
        refusal = e.what();
    }
    Hello hello{.algorithm = info ? info->name : algorithm};
    hello.pid = ::getpid();
    std::optional<ShmView> shm; // payloads of slot references live here
    if (!request.shm_path.empty()) {
        try {
            shm.emplace(request.shm_path, request.shm_token);
            hello.shm = true;
        } catch (const std::exception& e) {
            hello.shm_error = e.what(); // slam-run falls back to the pipe
        }
        hello.fifo =
            hello.shm && !request.fifo_down.empty() && is_fifo(request.fifo_down) && is_fifo(request.fifo_up);
    }
    if (info)
        for (const algorithm::SensorNeed& need : info->sensors)
            hello.consumes.push_back(need.kind);
    out.write(encode_hello(hello));
    out.flush();
    if (!version_error.empty()) throw UsageError(version_error);
    if (!refusal.empty()) {
        write_refusal(out, refusal);
        throw UsageError(refusal);
    }
    if (!setup_error.empty()) {
        write_refusal(out, setup_error);
        throw Failure(setup_error, kAlgorithmFailed);
    }
    stream::SensorInfo estimate;
    estimate.id = kAdapterEstimateId;
    estimate.kind = stream::SensorKind::Estimate;
    estimate.name = "estimate";
    estimate.algorithm = info->name;
    estimate.reference = "body";
    out.write(estimate); // the "ready" marker
    out.flush();

    InputWatch watch(in_fd);
    std::optional<FifoChannel> fifo;
    if (hello.fifo) {
        out.finish(); // the records go on in the FIFOs; stdin stays open for as long as slam-run wants us
        watch.busy(stream::kNoFrame); // a driver that gives up before opening its ends closes stdin
        try {
            fifo.emplace(request);
        } catch (const std::exception& e) {
            throw Failure(std::string("the FIFO channel: ") + e.what(), kCannotStart);
        }
        watch.idle();
        fifo->confirm(hello, estimate);
    }
    stream::Reader& input = fifo ? fifo->in : in;
    stream::Writer& output = fifo ? fifo->out : out;
    bool begun = false;
    auto begin = [&] {
        std::map<std::uint16_t, stream::SensorInfo> sensors;
        for (const auto& [id, sensor] : input.sensors())
            if (runner->consumes(sensor.kind)) sensors.emplace(id, sensor);
        runner->begin(sensors);
        begun = true;
    };
    try {
        stream::Record resolved;
        while (const stream::Record* r = input.next()) {
            if (r->header.type == kSlotRecordType) {
                resolved = resolve(shm, *r);
                r = &resolved;
            }
            if (!stream::is_sensor_data(r->header.type)) continue;
            const stream::RecordMeta meta{kAdapterEstimateId, r->header.frame_id, r->header.stamp_ns};
            Step step;
            if (runner->consumes(input.sensor(r->header.sensor_id).kind)) {
                watch.busy(r->header.frame_id);
                if (!begun) begin();
                step = runner->process(*r);
                watch.idle();
            }
            if (step.output.pose)
                output.write(stream::RecordType::EstimatedPose, meta,
                             stream::encode(stream::PoseRecord{*step.output.pose, 0}));
            for (const stream::Event& event : step.output.events)
                output.write(meta, event);
            output.write(meta, step.timing); // ends the answer to this record
            output.flush();
        }
        if (!begun) begin();
        for (const algorithm::FinalPose& p : runner->finish())
            output.write(stream::RecordType::EstimatedPose, {kAdapterEstimateId, p.frame_id, p.stamp_ns},
                         stream::encode(stream::PoseRecord{p.pose, stream::kPoseFinal}));
    } catch (const AlgorithmFailure& e) {
        write_refusal(output, e.what());
        throw Failure(e.what(), kAlgorithmFailed);
    } catch (const BadSlot& e) {
        write_refusal(output, e.what());
        throw Failure(e.what(), kCorrupt);
    }
    output.finish();
    return kOk;
}

} // namespace slamfuse::run
