#include "run/remote_runner.hpp"

#include "errors/errors.hpp"
#include "run/clock.hpp"
#include "run/fifo.hpp"
#include "run/process.hpp"
#include "run/protocol.hpp"
#include "run/stderr_tail.hpp"
#include "stream/error.hpp"
#include "stream/writer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <string_view>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace slamfuse::run {

namespace {

using Clock = std::chrono::steady_clock;

/// A record of the adapter's answer, copied out of the reader's buffer.
struct Message {
    stream::RecordHeader header{};
    std::vector<std::byte> payload;
    template <class T> T decode() const {
        stream::Record record;
        record.header = header;
        record.payload = payload;
        return stream::decode<T>(record);
    }
};

/// What the reader thread hands over: a message, or the end of the adapter's output.
struct Inbox {
    std::mutex mutex;
    std::condition_variable ready;
    std::deque<Message> messages;
    bool ended = false;
    bool complete = false; // the adapter's stream ended with its end record
    std::string error;     // why its output was unreadable ("" also when it wrote nothing at all)
    bool exited = false;   // the adapter process has ended (its output may still be draining)
};

/// How long the output of an adapter that has ended may take to drain to its end (something outside
/// its process group, such as a container, may hold the pipe open).
constexpr auto kDrainGrace = std::chrono::seconds(2);

std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", s);
    return buf;
}

class RemoteRunner final : public Runner {
  public:
    explicit RemoteRunner(const RemoteOptions& options)
        : options_(options), child_(options.command, {.keep_stderr = true, .on_exit = [this] { exited(); }}),
          writer_(child_.stdin_fd(), {.payload_crc = false}) {
        reader_ = std::thread([this] { read_replies(); });
        watchdog_ = std::thread([this] { watch(); });
    }

    ~RemoteRunner() override {
        {
            std::lock_guard lock(watch_mutex_);
            stopping_ = true;
        }
        watch_cv_.notify_all();
        child_.end();                               // its pipes close, so the reader thread ends
        if (!fifo_up_.empty()) poke_fifo(fifo_up_); // and its FIFO, which a container may hold open
        reader_.join();
        watchdog_.join();
        for (const std::string& path : {fifo_down_, fifo_up_})
            if (!path.empty()) ::unlink(path.c_str());
    }

    const std::string& name() const override { return hello_.algorithm; }
    bool consumes(stream::SensorKind kind) const override {
        return std::find(hello_.consumes.begin(), hello_.consumes.end(), kind) != hello_.consumes.end();
    }

    void begin(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        send([&] {
            for (const auto& [id, sensor] : sensors)
                out_->write(sensor);
        });
    }

    Step process(const stream::Record& record) override {
        frame_ = record.header.frame_id;
        const std::int64_t t0 = wall_now_ns();
        arm();
        send([&] {
            std::optional<SlotRefWire> ref;
            if (ring_ && stream::is_sensor_data(record.header.type)) ref = ring_->put(record);
            if (!ref) return out_->forward(record);
            stream::Payload payload;
            payload.head.resize(sizeof *ref);
            std::memcpy(payload.head.data(), &*ref, sizeof *ref);
            out_->write(static_cast<stream::RecordType>(kSlotRecordType), record.meta(), payload);
        });
        Step step;
        for (;;) {
            const std::optional<Message> m = next();
            if (!m) fail("while processing frame " + std::to_string(frame_));
            switch (static_cast<stream::RecordType>(m->header.type)) {
            case stream::RecordType::EstimatedPose:
                step.output.pose = m->decode<stream::PoseRecord>().pose;
                break;
            case stream::RecordType::Event:
                step.output.events.push_back(m->decode<stream::Event>());
                break;
            case stream::RecordType::Timing: {
                disarm();
                step.timing = m->decode<stream::Timing>();
                step.timing.transport_ns =
                    std::max<std::int64_t>(0, wall_now_ns() - t0 - step.timing.wall_ns);
                return step;
            }
            default:
                break; // sensor descriptions, provenance: nothing to do
            }
        }
    }

    std::vector<algorithm::FinalPose> finish() override {
        frame_ = stream::kNoFrame;
        arm();
        send([&] { out_->finish(); });
        fifo_writer_.reset();
        down_fd_.reset(); // the adapter has the whole stream; then stdin closes, as in pipe mode
        child_.close_stdin();
        std::vector<algorithm::FinalPose> poses;
        while (const std::optional<Message> m = next()) {
            if (m->header.type == static_cast<std::uint32_t>(stream::RecordType::EstimatedPose)) {
                const auto pose = m->decode<stream::PoseRecord>();
                poses.push_back({m->header.frame_id, m->header.stamp_ns, pose.pose});
            } else if (m->header.type == static_cast<std::uint32_t>(stream::RecordType::Event)) {
                last_error_ = m->decode<stream::Event>().message;
            }
        }
        disarm();
        const bool complete = inbox_.complete;
        const std::string exit = child_.describe_exit(options_.in_container);
        if (!complete || exit != "exited with status 0") fail("at the end of the run");
        return poses;
    }

    /// Sends the request and checks the answer (outside the constructor, so a refusal still runs the
    /// destructor that stops the threads).
    void handshake() {
        request_ =
            Request{.algorithm = options_.algorithm, .params = options_.params, .source = options_.source};
        Request& request = request_;
        offer_shm(request);
        arm(options_.start_timeout_s);
        try {
            writer_.write(encode_request(request));
            writer_.flush();
        } catch (const std::exception&) {
            // The adapter may already have gone; its output (or its absence) says why.
        }
        std::optional<Message> first = next();
        while (first && first->header.type == static_cast<std::uint32_t>(stream::RecordType::Provenance))
            first = next();
        if (!first || first->header.type != static_cast<std::uint32_t>(stream::RecordType::StreamInfo)) {
            if (!last_error_.empty()) throw Failure(last_error_, refusal_code());
            throw Failure(not_through("its handshake"), kCannotStart);
        }
        disarm();
        try {
            hello_ = decode_hello(first->decode<stream::StreamInfo>());
        } catch (const std::exception& e) {
            throw Failure(std::string("adapter ") + options_.label + ": " + e.what(), kCannotStart);
        }
        settle_shm();
        // Then its estimate sensor (ready), or an error event (it refused the algorithm or parameters, or
        // the algorithm's set-up failed).
        arm(options_.start_timeout_s);
        const std::optional<Message> ready = next();
        if (ready && ready->header.type == static_cast<std::uint32_t>(stream::RecordType::SensorInfo)) {
            disarm();
            if (hello_.fifo) open_fifo_channel();
            return;
        }
        if (!last_error_.empty()) throw Failure(last_error_, refusal_code());
        throw Failure(not_through("its set-up"), kCannotStart);
    }

  private:
    /// Told by the child's exit watch, on its thread.
    void exited() {
        std::lock_guard lock(inbox_.mutex);
        inbox_.exited = true;
        inbox_.ready.notify_all();
    }

    /// Waits (within the watchdog's deadline, if armed) for the adapter to end after its output did, and
    /// kills it if it does not within the grace.
    void await_exit() {
        {
            std::unique_lock lock(inbox_.mutex);
            inbox_.ready.wait_for(lock, kDrainGrace, [&] { return inbox_.exited; });
        }
        disarm();
        child_.kill();
    }

    /// Why the adapter did not get through `phase` of the start: "adapter 'X' exited with status 1 before
    /// its handshake; its stderr: ...", or that it did not answer within the start timeout.
    std::string not_through(const std::string& phase) {
        await_exit();
        std::string why = "adapter " + options_.label;
        if (timed_out_) {
            why += " did not answer within " + seconds(options_.start_timeout_s) +
                   " s (--start-timeout); killed";
        } else {
            why += " " + child_.describe_exit(options_.in_container) + " " +
                   (phase == "its handshake" ? "before" : "during") + " " + phase;
            if (!inbox_.error.empty()) why += " (its output: " + inbox_.error + ")";
        }
        return why + stderr_clause(child_.stderr_tail());
    }

    /// The exit code for an adapter that refused with an error event: 4 when its algorithm's set-up
    /// failed (the adapter exits 4), else 2 (an unknown algorithm or parameter).
    int refusal_code() {
        await_exit();
        const int status = child_.wait();
        return WIFEXITED(status) && WEXITSTATUS(status) == kAlgorithmFailed ? kAlgorithmFailed : kUsage;
    }

    /// Creates the shared-memory file and names it in the request (unless the pipe is asked for).
    void offer_shm(Request& request) {
        const ShmOptions& o = options_.shm;
        if (o.transport == Transport::Pipe || o.host_dir.empty()) {
            if (o.transport == Transport::Shm)
                throw Failure("--transport shm needs a shared folder (--shm-dir)", kUsage);
            return;
        }
        try {
            ring_.emplace(o.host_dir, o.config);
        } catch (const std::exception& e) {
            if (o.transport == Transport::Shm)
                throw Failure(std::string("cannot use shared memory: ") + e.what(), kCannotStart);
            if (o.note) o.note(std::string("payloads go through the pipe (") + e.what() + ")");
            return;
        }
        const std::string adapter_dir = o.adapter_dir.empty() ? o.host_dir : o.adapter_dir;
        request.shm_path = adapter_dir + "/" + ring_->file_name();
        request.shm_token = ring_->token();
        if (!o.fifo) return;
        try {
            for (const char* end : {".down", ".up"})
                make_fifo(o.host_dir + "/" + ring_->file_name() + end);
        } catch (const std::exception& e) {
            if (o.note) o.note(std::string("no FIFO channel (") + e.what() + ")");
            return;
        }
        std::lock_guard lock(inbox_.mutex);
        fifo_down_ = o.host_dir + "/" + ring_->file_name() + ".down";
        fifo_up_ = o.host_dir + "/" + ring_->file_name() + ".up";
        request.fifo_down = adapter_dir + "/" + ring_->file_name() + ".down";
        request.fifo_up = adapter_dir + "/" + ring_->file_name() + ".up";
    }

    /// The adapter took the FIFOs: the rest of our stream goes into one (it begins with the request again,
    /// as every stream begins with its stream info); the reader thread has turned to the other.
    void open_fifo_channel() {
        const pid_t pid = child_.pid();
        auto gone = [pid] {
            siginfo_t info{};
            return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
                   info.si_pid == pid;
        };
        try {
            down_fd_.emplace(open_fifo_for_writing_when_read(fifo_down_, start_timeout(), gone));
        } catch (const std::exception& e) {
            throw Failure("adapter " + options_.label + " did not start: " + e.what(), kCannotStart);
        }
        fifo_writer_.emplace(down_fd_->fd, stream::WriterOptions{.payload_crc = false});
        out_ = &*fifo_writer_;
        send([&] { out_->write(encode_request(request_)); });
        // Its confirmation on the other FIFO (its hello again): only then is it past the switch, so that
        // closing its stdin (at the end, or on giving up) cannot catch it in the middle.
        const auto deadline = Clock::now() + start_timeout();
        for (bool poked = false;;) {
            {
                std::unique_lock lock(inbox_.mutex);
                if (inbox_.ready.wait_for(lock, std::chrono::milliseconds(10),
                                          [&] { return !inbox_.messages.empty() || inbox_.ended; }))
                    break;
            }
            if (!poked && (gone() || Clock::now() > deadline)) {
                poke_fifo(fifo_up_); // the reader thread waits for a writer that will never come
                poked = true;
            }
        }
        const std::optional<Message> confirmation = next();
        if (confirmation &&
            confirmation->header.type == static_cast<std::uint32_t>(stream::RecordType::StreamInfo))
            return;
        const std::string why =
            gone() ? "it " + child_.describe_exit(options_.in_container) + stderr_clause(child_.stderr_tail())
                   : "no answer in " + seconds(options_.start_timeout_s) + " s";
        throw Failure("adapter " + options_.label + " did not confirm the FIFO channel: " + why,
                      kCannotStart);
    }

    /// After the hello: the file's name goes (the adapter has mapped it or will never), and without the
    /// adapter's mapping the payloads go on the pipe.
    void settle_shm() {
        if (!ring_) return;
        ring_->unlink();
        if (hello_.shm) return;
        ring_.reset();
        const std::string why =
            hello_.shm_error.empty() ? "it does not offer shared memory" : hello_.shm_error;
        if (options_.shm.transport == Transport::Shm)
            throw Failure("adapter " + options_.label + " cannot use shared memory: " + why, kCannotStart);
        if (options_.shm.note) options_.shm.note("payloads go through the pipe (the adapter: " + why + ")");
    }

    template <class F> void send(F&& f) {
        try {
            f();
            out_->flush();
        } catch (const std::exception&) {
            fail("while sending frame " + std::to_string(frame_)); // it stopped reading: it is gone
        }
    }

    /// The next message, or nothing once the adapter's output has ended.
    std::optional<Message> next() {
        std::unique_lock lock(inbox_.mutex);
        inbox_.ready.wait(lock, [&] { return !inbox_.messages.empty() || inbox_.ended || inbox_.exited; });
        if (inbox_.messages.empty() && !inbox_.ended) // it has ended: what it wrote before still drains
            inbox_.ready.wait_for(lock, kDrainGrace,
                                  [&] { return !inbox_.messages.empty() || inbox_.ended; });
        if (inbox_.messages.empty()) return std::nullopt;
        Message m = std::move(inbox_.messages.front());
        inbox_.messages.pop_front();
        if (m.header.type == static_cast<std::uint32_t>(stream::RecordType::Event)) {
            const auto event = m.decode<stream::Event>();
            if (event.kind == stream::EventKind::Error) last_error_ = event.message;
        }
        return m;
    }

    [[noreturn]] void fail(const std::string& when) {
        // Its output ended: it is ending by itself. A moment for its own exit status (a `docker exec`
        // client relays the signal that killed the adapter inside only when it exits by itself).
        for (int i = 0; i < 200 && !timed_out_ && !child_.exited(); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        child_.kill();
        disarm();
        std::string why;
        stream::EventKind kind = last_error_.empty() ? stream::EventKind::Crashed : stream::EventKind::Error;
        if (timed_out_) {
            kind = stream::EventKind::Timeout;
            why = "no answer within " + std::to_string(options_.frame_timeout_s) + " s; adapter killed";
        } else {
            why = "adapter " + child_.describe_exit(options_.in_container);
            if (!last_error_.empty())
                why += ": " + last_error_;
            else if (!inbox_.error.empty())
                why += " (its output: " + inbox_.error + ")";
        }
        throw AlgorithmFailure(kind, why + " " + when + stderr_clause(child_.stderr_tail()));
    }

    /// Hands every record of `fd`'s stream to the inbox; returns its stream info.
    stream::StreamInfo read_stream(int fd) {
        stream::Reader reader(fd, {.allow_mmap = false});
        while (const stream::Record* r = reader.next()) {
            Message m{r->header, {r->payload.begin(), r->payload.end()}};
            std::lock_guard lock(inbox_.mutex);
            inbox_.messages.push_back(std::move(m));
            inbox_.ready.notify_one();
        }
        return reader.info();
    }

    void read_replies() {
        std::string error;
        bool complete = false;
        try {
            const stream::StreamInfo hello = read_stream(child_.stdout_fd()); // decoded by the handshake
            const auto fifo = hello.extra.find(kFifoKey);
            const bool fifo_open = fifo != hello.extra.end() && fifo->second == "open";
            std::string up_path;
            {
                std::lock_guard lock(inbox_.mutex); // set by the handshake, on the other thread
                up_path = fifo_up_;
            }
            if (fifo_open && !up_path.empty()) { // its stdout ended after the hello: the rest comes here
                const FileDescriptor up{open_fifo_for_reading(up_path)};
                read_stream(up.fd);
            }
            complete = true;
        } catch (const stream::StreamError& e) {
            // Nothing at all (it ended before writing) is said by its exit, not as an unreadable stream.
            if (e.offset() != 0 || std::string_view(e.what()).rfind("empty input", 0) != 0) error = e.what();
        } catch (const std::exception& e) {
            error = e.what();
        }
        std::lock_guard lock(inbox_.mutex);
        inbox_.ended = true;
        inbox_.complete = complete;
        inbox_.error = error;
        inbox_.ready.notify_one();
    }

    /// For the waits of the FIFO switch (0: a day, as good as forever).
    std::chrono::milliseconds start_timeout() const {
        const double s = options_.start_timeout_s > 0 ? options_.start_timeout_s : 86400.0;
        return std::chrono::milliseconds(static_cast<std::int64_t>(s * 1000));
    }

    void arm(double timeout_s = -1) {
        if (timeout_s < 0) timeout_s = options_.frame_timeout_s;
        if (timeout_s <= 0) return;
        std::lock_guard lock(watch_mutex_);
        deadline_ = Clock::now() +
                    std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
        watch_cv_.notify_all();
    }
    void disarm() {
        std::lock_guard lock(watch_mutex_);
        deadline_.reset();
        watch_cv_.notify_all();
    }
    void watch() {
        std::unique_lock lock(watch_mutex_);
        while (!stopping_) {
            if (!deadline_) {
                watch_cv_.wait(lock);
            } else if (watch_cv_.wait_until(lock, *deadline_) == std::cv_status::timeout && deadline_ &&
                       Clock::now() >= *deadline_) {
                timed_out_ = true;
                deadline_.reset();
                child_.kill();
                if (!fifo_up_.empty()) poke_fifo(fifo_up_);
            }
        }
    }

    RemoteOptions options_;
    Inbox inbox_;                 // before the child: its exit watch tells it until the child is gone
    std::optional<ShmRing> ring_; // before the child: unmapped after the adapter is gone
    ChildProcess child_;
    stream::Writer writer_;                 // the adapter's stdin
    std::optional<FileDescriptor> down_fd_; // the FIFO channel's, once agreed
    std::optional<stream::Writer> fifo_writer_;
    stream::Writer* out_ = &writer_;  // where records go: stdin, or the FIFO
    std::string fifo_down_, fifo_up_; // our paths of the FIFOs, when offered
    Request request_;
    Hello hello_;
    std::thread reader_, watchdog_;
    std::mutex watch_mutex_;
    std::condition_variable watch_cv_;
    std::optional<Clock::time_point> deadline_;
    bool stopping_ = false;
    std::atomic<bool> timed_out_{false};
    std::uint64_t frame_ = stream::kNoFrame;
    std::string last_error_;
};

} // namespace

std::unique_ptr<Runner> make_remote_runner(const RemoteOptions& options) {
    try {
        auto runner = std::make_unique<RemoteRunner>(options);
        runner->handshake();
        return runner;
    } catch (const std::system_error& e) {
        throw Failure("adapter " + options.label + " cannot run: " + e.what(), kCannotStart);
    }
}

} // namespace slamfuse::run
