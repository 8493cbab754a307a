// A stage forwards what it does not consume and adds its provenance in pipeline order.
#include "read_paths.hpp"
#include "sample_streams.hpp"
#include "stream/error.hpp"
#include "stream/stage.hpp"
#include "stream/writer.hpp"

#include <doctest/doctest.h>

#include <csignal>
#include <unistd.h>

using namespace slamfuse;
using namespace slamfuse::stream;

namespace {

std::vector<std::byte> run_stage(const std::vector<std::byte>& input, test::ReadPath path, bool& failed,
                                 WriterOptions options = {}) {
    const std::string out = test::temp_dir() + "/out.slf";
    std::FILE* f = std::fopen(out.c_str(), "wb");
    failed = false;
    test::with_reader(input, path, [&](Reader& reader) {
        Writer w(::fileno(f), options);
        StageOutput stage(w, Provenance{"stage-b", "2", {"--x"}, ""});
        try {
            forward_all(reader, stage);
        } catch (const StreamError&) {
            failed = true;
        }
    });
    std::fclose(f);
    return test::read_file(out);
}

} // namespace

TEST_CASE(
    "forwarding keeps every record, its payload and its CRC, and appends provenance after earlier stages") {
    const auto input = test::sample_bytes(test::SampleSpec{});
    const auto in_offsets = test::record_offsets(input);
    for (auto path : test::kReadPaths) {
        bool failed;
        const auto output = run_stage(input, path, failed);
        CHECK_FALSE(failed);
        const auto out_offsets = test::record_offsets(output);
        REQUIRE(out_offsets.size() == in_offsets.size() + 1);
        // Output record k+1 (k >= 2) is input record k: same bytes from type to stamp, same payload and CRC.
        for (std::size_t k = 2; k + 1 < in_offsets.size(); ++k) {
            const auto a = in_offsets[k], b = out_offsets[k + 1];
            CHECK(std::memcmp(input.data() + a, output.data() + b, 8) == 0); // type, flags
            CHECK(std::memcmp(input.data() + a + 24, output.data() + b + 24, 36) ==
                  0); // frame .. payload crc
            const std::size_t len = in_offsets[k + 1] - a - 64;
            CHECK(std::memcmp(input.data() + a + 64, output.data() + b + 64, len) == 0);
        }
        std::vector<std::string> tools;
        test::with_reader(output, test::ReadPath::Mapped, [&](Reader& reader) {
            std::vector<RecordType> order;
            while (const Record* r = reader.next()) {
                order.push_back(r->type());
                if (r->type() == RecordType::Provenance) tools.push_back(decode<Provenance>(*r).tool);
            }
            CHECK(reader.complete());
            REQUIRE(order.size() >= 4);
            CHECK(order[0] == RecordType::StreamInfo);
            CHECK(order[1] == RecordType::Provenance);
            CHECK(order[2] == RecordType::Provenance);
            CHECK(order[3] == RecordType::SensorInfo);
        });
        CHECK(tools == std::vector<std::string>{"stream-fixture", "stage-b"});
    }
}

TEST_CASE("a truncated input reaches the next stage record by record, and the output is marked truncated") {
    const test::SampleSpec spec{};
    const auto full = test::sample_bytes(spec);
    const auto offsets = test::record_offsets(full);
    const std::size_t cut = offsets[12] + 70; // inside record 12
    const std::vector<std::byte> input(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(cut));
    for (auto path : test::kReadPaths) {
        bool failed;
        const auto output = run_stage(input, path, failed);
        CHECK(failed);
        std::uint64_t records = 0;
        bool truncated = false;
        test::with_reader(output, test::ReadPath::Pipe, [&](Reader& reader) {
            try {
                while (reader.next())
                    ++records;
            } catch (const StreamError& e) {
                truncated = std::string(e.what()).find("without an end record") != std::string::npos;
            }
        });
        CHECK(records == 12 + 1); // the 12 whole records and this stage's provenance
        CHECK(truncated);
    }
}

TEST_CASE("the background writer writes the bytes the direct one writes, also for a truncated input") {
    // 320 x 240 images: 77 KiB colour and 154 KiB depth payloads, forwarded by sendfile from a mapping;
    // a 4 KiB buffer hands the gathered small records over every few records.
    const test::SampleSpec spec{.frames = 4, .width = 320, .height = 240, .points = 3000};
    const auto full = test::sample_bytes(spec);
    const auto offsets = test::record_offsets(full);
    const std::vector<std::byte> cut(full.begin(),
                                     full.begin() + static_cast<std::ptrdiff_t>(offsets[15] + 70));
    for (const auto* input : {&full, &cut})
        for (auto path : test::kReadPaths) {
            bool failed_direct, failed_background;
            const auto direct = run_stage(*input, path, failed_direct, {.buffer_size = 4096});
            const auto background =
                run_stage(*input, path, failed_background, {.buffer_size = 4096, .background = true});
            CHECK(failed_direct == (input == &cut));
            CHECK(failed_background == failed_direct);
            CHECK(background.size() == direct.size());
            CHECK(background == direct);
        }
}

TEST_CASE("the background writer reports a closed next stage as BrokenPipe") {
    std::signal(SIGPIPE, SIG_IGN);
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    ::close(fds[0]); // the next stage is gone
    Writer w(fds[1], {.background = true});
    const std::vector<std::byte> small(1024, std::byte{7}); // gathered, then written by the thread
    bool broken = false;
    try {
        for (int i = 0; i < 4096; ++i)
            w.write(RecordType::Event, RecordMeta{0, 0, 0}, Payload{{}, small});
        w.finish();
    } catch (const BrokenPipe&) {
        broken = true;
    }
    CHECK(broken);
    ::close(fds[1]);
}
