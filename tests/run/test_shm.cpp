// Payloads through shared memory: the ring and its slot references, the same outputs as over pipes,
// nothing left behind after a crash or a hang, corrupt references refused clearly, fallback to pipes.
#include "run/protocol.hpp"
#include "run/shm.hpp"
#include "run_support.hpp"
#include "sample_streams.hpp"
#include "stream/writer.hpp"

#include <cstring>
#include <doctest/doctest.h>
#include <fcntl.h>
#include <filesystem>
#include <unistd.h>

using namespace slamfuse;
using stream::RecordType;

namespace {

/// A data record over `bytes` as a reader would hand it out.
stream::Record record_of(const std::vector<std::byte>& bytes, std::uint64_t frame) {
    stream::Record r;
    r.header.type = static_cast<std::uint32_t>(RecordType::Image);
    r.header.payload_size = bytes.size();
    r.header.frame_id = frame;
    r.header.sensor_id = 3;
    r.payload = bytes;
    return r;
}

/// The slot-reference record that stands for `ref`.
stream::Record ref_record(const run::SlotRefWire& ref, std::vector<std::byte>& storage) {
    storage.resize(sizeof ref);
    std::memcpy(storage.data(), &ref, sizeof ref);
    stream::Record r;
    r.header.type = run::kSlotRecordType;
    r.header.frame_id = 7;
    r.header.sensor_id = 3;
    r.payload = storage;
    return r;
}

std::vector<std::byte> bytes(std::size_t n, int seed) {
    std::vector<std::byte> b(n);
    for (std::size_t i = 0; i < n; ++i)
        b[i] = static_cast<std::byte>((i * 31 + static_cast<std::size_t>(seed)) & 0xFF);
    return b;
}

std::size_t files_in(const std::string& dir) {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

std::string slam_run(const std::string& args, const std::string& in, const std::string& out) {
    return "timeout 60 " + test::bin("slam-run") + " " + args + " < '" + in + "' > '" + out + "'";
}

/// FNV-1a 64 of a payload (the digest adapter's answer, computed here from the input file).
std::uint64_t fnv(const std::vector<std::byte>& payload) {
    std::uint64_t h = 14695981039346656037ull;
    for (std::byte b : payload)
        h = (h ^ static_cast<std::uint64_t>(b)) * 1099511628211ull;
    return h;
}

} // namespace

TEST_CASE("shm: a payload put in the ring is read back through its reference, in place") {
    const std::string dir = test::temp_dir();
    run::ShmRing ring(dir, {.slots = 2, .slot_size = 1 << 16, .min_payload = 100});
    REQUIRE(files_in(dir) == 1);
    const run::ShmView view(dir + "/" + ring.file_name(), ring.token());
    ring.unlink();
    CHECK(files_in(dir) == 0); // the mappings outlive the name
    const std::vector<std::byte> a = bytes(5000, 1), b = bytes(70000, 2), small = bytes(99, 3);
    CHECK_FALSE(ring.put(record_of(small, 0))); // below min_payload: stays on the pipe
    CHECK_FALSE(ring.put(record_of(b, 0)));     // bigger than a slot: stays on the pipe
    const auto ref = ring.put(record_of(a, 7));
    REQUIRE(ref);
    CHECK(ref->slot == 0);
    CHECK(ref->ticket == 1);
    std::vector<std::byte> storage;
    const stream::Record got = view.resolve(ref_record(*ref, storage));
    CHECK(got.type() == RecordType::Image);
    CHECK(got.header.payload_size == 5000);
    CHECK(got.header.frame_id == 7);
    CHECK(got.header.sensor_id == 3);
    REQUIRE(got.payload.size() == 5000);
    CHECK(std::memcmp(got.payload.data(), a.data(), a.size()) == 0);
    CHECK(got.payload.data() != a.data()); // a view of the mapping, not of the source
}

TEST_CASE("shm: stale, out-of-range and malformed references are refused with a clear message") {
    const std::string dir = test::temp_dir();
    run::ShmRing ring(dir, {.slots = 2, .slot_size = 1 << 16, .min_payload = 1});
    const run::ShmView view(dir + "/" + ring.file_name(), ring.token());
    const std::vector<std::byte> a = bytes(5000, 1);
    const auto first = ring.put(record_of(a, 0));
    ring.put(record_of(a, 1));
    ring.put(record_of(a, 2)); // ticket 3 reuses slot 0: the first reference is stale now
    REQUIRE(first);
    std::vector<std::byte> storage;
    CHECK_THROWS_WITH(view.resolve(ref_record(*first, storage)),
                      "bad shared-memory slot reference: slot 0 holds write 3 (5000 bytes), the reference "
                      "names write 1 (5000 bytes)");
    run::SlotRefWire bad = *first;
    bad.slot = 9;
    CHECK_THROWS_WITH(view.resolve(ref_record(bad, storage)),
                      "bad shared-memory slot reference: slot 9 of 2");
    bad = *first;
    bad.size = 1 << 20;
    CHECK_THROWS_WITH(view.resolve(ref_record(bad, storage)),
                      "bad shared-memory slot reference: 1048576 bytes, more than a slot's 65536");
    bad = *first;
    bad.type = static_cast<std::uint32_t>(RecordType::Event);
    CHECK_THROWS_WITH(view.resolve(ref_record(bad, storage)), doctest::Contains("not sensor data"));
    stream::Record shortened = ref_record(*first, storage);
    shortened.payload = shortened.payload.first(10);
    CHECK_THROWS_WITH(view.resolve(shortened),
                      "bad shared-memory slot reference: a payload of 10 bytes, expected 64");
    // Mapping with the wrong token, or a file that is not there.
    CHECK_THROWS_WITH(run::ShmView(dir + "/" + ring.file_name(), ring.token() + 1),
                      doctest::Contains("its token is not the one slam-run named"));
    CHECK_THROWS_WITH(run::ShmView(dir + "/nothing", 1), doctest::Contains("No such file or directory"));
}

TEST_CASE("shm: --exec gives the same output through shared memory as through pipes") {
    // 64 x 64 images: 4160-byte payloads, above the 4096-byte threshold for shared memory.
    const std::string in = test::sample_file(5, 64, 64), dir = test::temp_dir(), shm = test::temp_dir();
    const std::string digest = " --exec '" + test::bin("fault-adapter") + " digest'";
    test::Run r = test::sh(slam_run("--transport pipe" + digest, in, dir + "/pipe.slf"));
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    r = test::sh(slam_run("--transport shm --shm-dir " + shm + digest, in, dir + "/shm.slf"));
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    CHECK(r.err.empty());
    CHECK(files_in(shm) == 0);
    // Input from a pipe, not a mapped file: the payloads are copied from the reader's buffer instead.
    r = test::sh("cat '" + in + "' | " +
                 slam_run("--transport shm --shm-dir " + shm + digest, "/dev/stdin", dir + "/cat.slf"));
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const test::Output pipe = test::read_output(dir + "/pipe.slf");
    REQUIRE(pipe.complete);
    for (const char* name : {"shm", "cat"}) {
        CAPTURE(name);
        const test::Output mem = test::read_output(dir + "/" + name + ".slf");
        REQUIRE(mem.complete);
        REQUIRE(pipe.records.size() == mem.records.size());
        for (std::size_t i = 0; i < pipe.records.size(); ++i) {
            const test::Rec &p = pipe.records[i], &m = mem.records[i];
            CHECK(p.header.type == m.header.type);
            if (p.type() == RecordType::Timing || p.type() == RecordType::Provenance) continue; // times, args
            CHECK(p.header.frame_id == m.header.frame_id);
            CHECK(p.payload == m.payload);
        }
    }
    const test::Output mem = test::read_output(dir + "/shm.slf");
    // And what the adapter was handed is the input's images, byte for byte.
    const test::Output input = test::read_output(in);
    const auto images = input.of(RecordType::Image);
    const auto est = mem.of(RecordType::EstimatedPose);
    REQUIRE(images.size() == 5);
    REQUIRE(est.size() == 5);
    for (std::size_t f = 0; f < 5; ++f) {
        const std::uint64_t h = fnv(images[f]->payload);
        const auto pose = est[f]->as<stream::PoseRecord>().pose;
        CHECK(pose.t[0] == double(h & 0xFFFFFFFFu));
        CHECK(pose.t[1] == double(h >> 32));
        CHECK(pose.t[2] == 4160.0);
    }
}

TEST_CASE(
    "shm: beside shared memory the session moves to the FIFO channel: stdout holds the handshake only") {
    // The adapter's stdout is copied to a file on its way to slam-run (tee): with the FIFO channel it is a
    // complete stream of the hello and the ready marker, and every answer came through the FIFO.
    const std::string in = test::sample_file(4, 64, 64), dir = test::temp_dir(), shm = test::temp_dir();
    const std::string tap = dir + "/adapter-stdout.slf";
    for (const bool fifo : {true, false}) {
        CAPTURE(fifo);
        const std::string adapter = "sh -c '" + test::bin("slam-adapter") + " | tee " + tap + "'";
        const std::string transport = fifo ? "--transport shm --shm-dir " + shm : "--transport pipe";
        const test::Run r =
            test::sh(slam_run("gt " + transport + " --exec \"" + adapter + "\"", in, dir + "/out.slf"));
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        CHECK(test::read_output(dir + "/out.slf").of(RecordType::EstimatedPose).size() == 4);
        const test::Output o = test::read_output(tap);
        CHECK(o.complete);
        // stream info (the hello), the estimate sensor; through pipes also a pose and a timing a frame
        CHECK(o.records.size() == (fifo ? 2u : 2u + 4 * 2));
        CHECK(o.of(RecordType::EstimatedPose).size() == (fifo ? 0u : 4u));
        CHECK(files_in(shm) == 0); // the FIFOs are gone with the run
    }
    // A stream of no frames: the run ends right after the switch, which must not catch the adapter in it.
    const std::string empty = dir + "/empty.slf";
    REQUIRE(test::sh(test::bin("stream-fixture") + " make --frames 0 > " + empty).exit_code == 0);
    for (int i = 0; i < 5; ++i) {
        const test::Run r = test::sh(
            slam_run("null --transport shm --shm-dir " + shm + " --exec " + test::bin("slam-adapter"), empty,
                     dir + "/out.slf"));
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        CHECK(test::read_output(dir + "/out.slf").complete);
    }
}

TEST_CASE("shm: a crashed or hung adapter leaves no file behind and no hang") {
    const std::string in = test::sample_file(6, 64, 64), dir = test::temp_dir(), shm = test::temp_dir();
    const std::string fault = test::bin("fault-adapter");
    for (const char* mode : {"segv", "hang"}) {
        CAPTURE(mode);
        const test::Run r =
            test::sh(slam_run("--transport shm --shm-dir " + shm + " --frame-timeout 2 --exec " + fault +
                                  " --param mode=" + std::string(mode) + " --param at=2",
                              in, dir + "/out.slf"));
        CHECK(r.exit_code == 4);
        const test::Output o = test::read_output(dir + "/out.slf");
        REQUIRE(o.complete);
        std::vector<std::uint64_t> frames;
        for (const test::Rec* p : o.of(RecordType::EstimatedPose))
            frames.push_back(p->header.frame_id);
        CHECK(frames == std::vector<std::uint64_t>{0, 1});
        CHECK(o.of(RecordType::Image).size() == 6);
        CHECK(files_in(shm) == 0);
    }
}

TEST_CASE("shm: an adapter handed a corrupt slot reference says so in one line, exit 3") {
    // A driver's stream written by hand: the request naming a real shared-memory file, a camera, and a
    // reference to a slot that does not exist.
    const std::string dir = test::temp_dir(), shm = test::temp_dir(), path = dir + "/driver.slf";
    run::ShmRing ring(shm, {.slots = 4, .slot_size = 1 << 16});
    {
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        REQUIRE(fd >= 0);
        stream::Writer w(fd);
        run::Request request{
            .algorithm = "null", .shm_path = shm + "/" + ring.file_name(), .shm_token = ring.token()};
        w.write(run::encode_request(request));
        stream::SensorInfo camera;
        camera.id = 0;
        camera.name = "cam";
        w.write(camera);
        run::SlotRefWire ref{};
        ref.type = static_cast<std::uint32_t>(RecordType::Image);
        ref.slot = 7;
        ref.ticket = 1;
        ref.size = 4160;
        stream::Payload payload;
        payload.head.resize(sizeof ref);
        std::memcpy(payload.head.data(), &ref, sizeof ref);
        w.write(static_cast<RecordType>(run::kSlotRecordType), {0, 0, 0}, payload);
        w.finish();
        ::close(fd);
    }
    const test::Run r = test::sh("timeout 20 " + test::bin("slam-adapter") + " < '" + path + "' > /dev/null");
    CHECK(r.exit_code == 3);
    CHECK(r.err == "slam-adapter: error: bad shared-memory slot reference: slot 7 of 4\n");
}

TEST_CASE("shm: a folder the adapter cannot see falls back to pipes, or fails clearly with --transport shm") {
    const std::string in = test::sample_file(3, 64, 64), dir = test::temp_dir(), shm = test::temp_dir();
    const std::string exec = " --exec '" + test::bin("fault-adapter") + " digest'";
    test::Run r = test::sh(slam_run("--shm-dir " + shm + ":/no/such/folder" + exec, in, dir + "/a.slf"));
    CHECK(r.exit_code == 0);
    CHECK(r.err.find("slam-run: note: payloads go through the pipe (the adapter: cannot open "
                     "/no/such/folder/slamfuse-shm-") == 0);
    CHECK(test::read_output(dir + "/a.slf").of(RecordType::EstimatedPose).size() == 3);
    r = test::sh(
        slam_run("--transport shm --shm-dir " + shm + ":/no/such/folder" + exec, in, dir + "/b.slf"));
    CHECK(r.exit_code == 5);
    CHECK(r.err.find("slam-run: error: did not start: adapter '") == 0);
    CHECK(r.err.find("cannot use shared memory: cannot open /no/such/folder/") != std::string::npos);
    CHECK(files_in(shm) == 0);
    r = test::sh(slam_run("--transport shm --shm-dir /no/such/folder" + exec, in, dir + "/c.slf"));
    CHECK(r.exit_code == 5);
    CHECK(r.err.find(
              "slam-run: error: did not start: cannot use shared memory: cannot create /no/such/folder/") ==
          0);
    CHECK(test::read_output(dir + "/c.slf").complete);
    r = test::sh(slam_run("--shm-dir relative/dir" + exec, in, dir + "/d.slf"));
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("--shm-dir: expected HOST_DIR[:ADAPTER_DIR], absolute paths") != std::string::npos);
}
