// Corrupt, truncated and unexpected input: a clear StreamError at the right offset, after every good record.
#include "read_paths.hpp"
#include "sample_streams.hpp"
#include "stream/crc32c.hpp"
#include "stream/error.hpp"
#include "stream/writer.hpp"

#include <cstring>
#include <doctest/doctest.h>
#include <random>

using namespace slamfuse;
using namespace slamfuse::stream;
using test::ReadPath;

namespace {

struct Outcome {
    std::uint64_t records = 0; // returned by next()
    bool complete = false;
    bool failed = false;
    std::uint64_t error_offset = 0;
    std::string error;
};

Outcome read_all(const std::vector<std::byte>& bytes, ReadPath path, ReaderOptions options = {}) {
    Outcome o;
    test::with_reader(
        bytes, path,
        [&](Reader& reader) {
            try {
                while (reader.next())
                    ++o.records;
            } catch (const StreamError& e) {
                o.failed = true;
                o.error_offset = e.offset();
                o.error = e.what();
            }
            o.complete = reader.complete();
        },
        options);
    return o;
}

template <class T> void put(std::vector<std::byte>& bytes, std::size_t at, T value) {
    std::memcpy(bytes.data() + at, &value, sizeof value);
}
template <class T> T get(const std::vector<std::byte>& bytes, std::size_t at) {
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    return v;
}
// Recompute a record header's CRC (bytes [0, 60) at `at`) after editing it.
void reseal(std::vector<std::byte>& bytes, std::size_t at) {
    put(bytes, at + 60, crc32c(bytes.data() + at, 60));
}

const test::SampleSpec kSmall{2, 4, 2, 3, 2, 100'000'000};

} // namespace

TEST_CASE("a complete stream reads to its end on both paths") {
    const auto bytes = test::sample_bytes(kSmall);
    for (auto path : test::kReadPaths) {
        const Outcome o = read_all(bytes, path);
        CHECK_FALSE(o.failed);
        CHECK(o.complete);
        CHECK(o.records == test::sample_records(kSmall));
    }
}

TEST_CASE("truncation at every record boundary and inside every record: good records first, then an error") {
    const auto bytes = test::sample_bytes(kSmall);
    const auto offsets = test::record_offsets(bytes);
    REQUIRE(offsets.size() == test::sample_records(kSmall) + 1); // + end record
    // Every byte of the file header, and for every record: its start, inside its header, the start of
    // its payload, inside the payload, and its last byte.
    std::vector<std::size_t> cuts;
    for (std::size_t c = 0; c <= 64; ++c)
        cuts.push_back(c);
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        const std::size_t begin = offsets[i], end = i + 1 < offsets.size() ? offsets[i + 1] : bytes.size();
        for (std::size_t c : {begin, begin + 1, begin + 31, begin + 63, begin + 64, begin + 65,
                              (begin + 64 + end) / 2, end - 1})
            if (c < bytes.size()) cuts.push_back(c);
    }
    ReaderOptions small_blocks; // also makes records straddle block reads on the pipe path
    small_blocks.block_size = 256;
    for (auto path : test::kReadPaths) {
        CAPTURE(test::name(path));
        for (std::size_t cut : cuts) {
            CAPTURE(cut);
            const std::vector<std::byte> part(bytes.begin(),
                                              bytes.begin() + static_cast<std::ptrdiff_t>(cut));
            const Outcome o = read_all(part, path, small_blocks);
            REQUIRE(o.failed);
            CHECK_FALSE(o.complete);
            // Records whose every byte is before the cut (the end record is never returned).
            std::uint64_t whole = 0, last_good_end = cut < 64 ? 0 : 64;
            for (std::size_t i = 0; i + 1 < offsets.size(); ++i)
                if (offsets[i + 1] <= cut) {
                    ++whole;
                    last_good_end = offsets[i + 1];
                }
            CHECK(o.records == whole);
            CHECK(o.error_offset == (cut < 64 ? 0 : last_good_end));
            CHECK(o.error.find(cut == 0 ? "empty" : (cut < 8 ? "magic" : "truncated")) != std::string::npos);
        }
    }
}

TEST_CASE("a corrupt record header is caught by its CRC, at its offset, after the records before it") {
    const auto good = test::sample_bytes(kSmall);
    const auto offsets = test::record_offsets(good);
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        for (std::size_t byte : {0, 8, 15, 24, 33, 40, 59}) {
            auto bytes = good;
            bytes[offsets[i] + byte] ^= std::byte{0x10};
            for (auto path : test::kReadPaths) {
                const Outcome o = read_all(bytes, path);
                CHECK(o.failed);
                CHECK(o.records == i);
                CHECK(o.error_offset == offsets[i]);
                CHECK(o.error.find("CRC") != std::string::npos);
            }
        }
    }
}

TEST_CASE("a corrupt payload is caught when payload CRCs are verified") {
    auto bytes = test::sample_bytes(kSmall);
    const auto offsets = test::record_offsets(bytes);
    const std::size_t image = offsets[7 + 1]; // frame 0: imu, image, ...
    REQUIRE(get<std::uint32_t>(bytes, image) == static_cast<std::uint32_t>(RecordType::Image));
    bytes[image + 64 + 64 + 3] ^= std::byte{1}; // a pixel
    for (auto path : test::kReadPaths) {
        CHECK_FALSE(read_all(bytes, path).failed); // headers alone are fine
        ReaderOptions verify;
        verify.verify_payload_crc = true;
        const Outcome o = read_all(bytes, path, verify);
        CHECK(o.failed);
        CHECK(o.error_offset == image);
        CHECK(o.records == 8);
        CHECK(o.error.find("payload") != std::string::npos);
    }
}

TEST_CASE("bad starts: empty, garbage, wrong magic, text-mode mangling, unknown major version") {
    const auto good = test::sample_bytes(kSmall);
    auto expect = [](const std::vector<std::byte>& bytes, const char* words) {
        for (auto path : test::kReadPaths) {
            const Outcome o = read_all(bytes, path);
            CHECK(o.failed);
            CHECK(o.records == 0);
            CHECK_MESSAGE(o.error.find(words) != std::string::npos, o.error);
        }
    };
    expect({}, "empty");
    std::mt19937 rng(7);
    std::vector<std::byte> garbage(10000);
    for (auto& b : garbage)
        b = static_cast<std::byte>(rng());
    expect(garbage, "bad magic");
    const std::string text = "timestamp tx ty tz qx qy qz qw\n1.0 0 0 0 0 0 0 1\n";
    expect({reinterpret_cast<const std::byte*>(text.data()),
            reinterpret_cast<const std::byte*>(text.data() + text.size())},
           "bad magic");
    auto mangled = good; // CR LF -> LF, as a text-mode copy does
    mangled.erase(mangled.begin() + 4);
    expect(mangled, "text-mode");
    auto future = good;
    put<std::uint16_t>(future, 8, 2);
    put<std::uint16_t>(future, 10, 0);
    expect(future, "unsupported stream version 2.0");
    auto header = good;
    header[20] ^= std::byte{1};
    expect(header, "corrupt file header");
}

TEST_CASE("a newer minor version is read") {
    auto bytes = test::sample_bytes(kSmall);
    put<std::uint16_t>(bytes, 10, 7);
    put(bytes, 60, crc32c(bytes.data(), 60));
    for (auto path : test::kReadPaths) {
        const Outcome o = read_all(bytes, path);
        CHECK_FALSE(o.failed);
        CHECK(o.complete);
    }
}

TEST_CASE("a payload size above the cap is refused before anything is allocated") {
    auto bytes = test::sample_bytes(kSmall);
    const auto offsets = test::record_offsets(bytes);
    put<std::uint64_t>(bytes, offsets[3] + 8, std::uint64_t{1} << 40); // 1 TiB, with a valid header CRC
    reseal(bytes, offsets[3]);
    for (auto path : test::kReadPaths) {
        const Outcome o = read_all(bytes, path);
        CHECK(o.failed);
        CHECK(o.records == 3);
        CHECK(o.error_offset == offsets[3]);
        CHECK(o.error.find("above the cap") != std::string::npos);
    }
    ReaderOptions small;
    small.max_payload = 100; // the sample's sensor descriptions are larger
    const Outcome o = read_all(test::sample_bytes(kSmall), ReadPath::Pipe, small);
    CHECK(o.failed);
    CHECK(o.error.find("above the cap of 100") != std::string::npos);
}

TEST_CASE("a header that claims more payload than arrives is a truncation, not a huge allocation") {
    auto bytes = test::sample_bytes(kSmall);
    const auto offsets = test::record_offsets(bytes);
    put<std::uint64_t>(bytes, offsets[5] + 8, std::uint64_t{900} << 20); // under the 1 GiB cap
    reseal(bytes, offsets[5]);
    for (auto path : test::kReadPaths) {
        const Outcome o = read_all(bytes, path);
        CHECK(o.failed);
        CHECK(o.records == 5);
        CHECK(o.error.find("truncated") != std::string::npos);
    }
}

TEST_CASE("lost, repeated or reordered records are caught by their sequence numbers") {
    const auto good = test::sample_bytes(kSmall);
    const auto offsets = test::record_offsets(good);
    // Cut record 9 out: record 10 then arrives where 9 was expected.
    auto lost = good;
    lost.erase(lost.begin() + static_cast<std::ptrdiff_t>(offsets[9]),
               lost.begin() + static_cast<std::ptrdiff_t>(offsets[10]));
    for (auto path : test::kReadPaths) {
        const Outcome o = read_all(lost, path);
        CHECK(o.failed);
        CHECK(o.records == 9);
        CHECK(o.error_offset == offsets[9]);
        CHECK(o.error.find("sequence 10, expected 9") != std::string::npos);
    }
}

TEST_CASE("order rules: stream info first, data only from declared sensors, an end count that matches") {
    auto write_stream = [](auto&& body) {
        const std::string file = test::temp_dir() + "/s.slf";
        std::FILE* f = std::fopen(file.c_str(), "wb");
        {
            Writer w(::fileno(f));
            body(w);
        }
        std::fclose(f);
        return test::read_file(file);
    };
    const auto no_info = write_stream([](Writer& w) {
        w.write(Provenance{"x", "1", {}, ""});
        w.finish();
    });
    const auto undeclared = write_stream([](Writer& w) {
        w.write(StreamInfo{});
        w.write(RecordType::GroundTruthPose, {9, 0, 0}, encode(PoseRecord{}));
        w.finish();
    });
    for (auto path : test::kReadPaths) {
        Outcome o = read_all(no_info, path);
        CHECK(o.error.find("first record is provenance") != std::string::npos);
        o = read_all(undeclared, path);
        CHECK(o.records == 1);
        CHECK(o.error.find("undeclared sensor 9") != std::string::npos);
    }
    auto bad_end = test::sample_bytes(kSmall);
    const auto offsets = test::record_offsets(bad_end);
    put<std::uint64_t>(bad_end, offsets.back() + 64, 3); // the end record's count
    put<std::uint32_t>(bad_end, offsets.back() + 44, crc32c(bad_end.data() + offsets.back() + 64, 64));
    reseal(bad_end, offsets.back());
    for (auto path : test::kReadPaths) {
        const Outcome o = read_all(bad_end, path);
        CHECK(o.failed);
        CHECK(o.records == test::sample_records(kSmall));
        CHECK(o.error.find("end record counts 3") != std::string::npos);
    }
}

TEST_CASE("unknown ancillary records are returned, unknown critical records are refused") {
    auto write_with = [](std::uint32_t type) {
        const std::string file = test::temp_dir() + "/u.slf";
        std::FILE* f = std::fopen(file.c_str(), "wb");
        {
            Writer w(::fileno(f));
            w.write(StreamInfo{});
            const std::string text = "from the future";
            w.write(static_cast<RecordType>(type), {kNoSensor, 3, 99},
                    Payload{{reinterpret_cast<const std::byte*>(text.data()),
                             reinterpret_cast<const std::byte*>(text.data() + text.size())},
                            {}});
            w.finish();
        }
        std::fclose(f);
        return test::read_file(file);
    };
    const auto ancillary = write_with(0x8F01), critical = write_with(0x0F01);
    for (auto path : test::kReadPaths) {
        test::with_reader(ancillary, path, [](Reader& reader) {
            REQUIRE(reader.next()); // stream info
            const Record* r = reader.next();
            REQUIRE(r);
            CHECK(r->header.type == 0x8F01u);
            CHECK(std::string(reinterpret_cast<const char*>(r->payload.data()), r->payload.size()) ==
                  "from the future");
            CHECK(reader.next() == nullptr);
            CHECK(reader.complete());
        });
        const Outcome o = read_all(critical, path);
        CHECK(o.failed);
        CHECK(o.records == 1);
        CHECK(o.error.find("unknown critical record type 0x0f01") != std::string::npos);
    }
}
