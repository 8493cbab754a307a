// slam-convert info and the shared CLI behaviour, through the real binaries.
#include "support.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

using slamfuse::test::bin;
using slamfuse::test::sh;

namespace {

const std::string kConvert = bin("slam-convert");
const std::string kFixture = bin("stream-fixture");

std::string make_stream(const std::string& args = "") {
    const std::string path = slamfuse::test::temp_dir() + "/s.slf";
    REQUIRE(sh(kFixture + " make " + args + " > " + path).exit_code == 0);
    return path;
}

} // namespace

TEST_CASE("info describes a complete stream: sensors, counts, time span, status") {
    const auto s = make_stream("--frames 3");
    const auto r = sh(kConvert + " info < " + s);
    CHECK(r.exit_code == 0);
    CHECK(r.err.empty());
    // The fixture writes 7 leading records and 5 per frame (tests/support/sample_streams.hpp).
    CHECK(r.out.find("records   22 in 3 frames") != std::string::npos);
    CHECK(r.out.find("(memory-mapped)") != std::string::npos);
    CHECK(r.out.find("[0] cam0 (camera) 10 Hz 16x8 mono8 fx=20 fy=21 cx=8 cy=4 radtan") != std::string::npos);
    CHECK(r.out.find("[1] depth0 (depth)") != std::string::npos);
    CHECK(r.out.find("dataset   sample / seq-01") != std::string::npos);
    CHECK(r.out.find("stage     stream-fixture 0 make") != std::string::npos);
    // Frames are 100 ms apart from 1e18 ns: the span is printed to the nanosecond.
    CHECK(r.out.find("time      1000000000.000000000 .. 1000000000.200000000 s (0.200000000 s)") !=
          std::string::npos);
    CHECK(r.out.find("status    complete") != std::string::npos);
}

TEST_CASE("info --json: counts by type and sensor") {
    const auto s = make_stream("--frames 4");
    const auto r = sh(kConvert + " info --json --verify -i " + s);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["schema"] == "slamfuse.info/1");
    CHECK(j["complete"] == true);
    CHECK(j["records"] == 7 + 5 * 4);
    CHECK(j["frames"] == 4);
    CHECK(j["sensors"].size() == 5);
    CHECK(j["sensors"][0]["intrinsics"][1] == 21.0);
    int images = 0;
    for (const auto& c : j["counts"])
        if (c["type"] == "image") images += c["records"].get<int>();
    CHECK(images == 4);
    CHECK(j["time"]["span_s"].get<double>() == doctest::Approx(0.3));
}

TEST_CASE("info on a pipe reads the block path and gives the same counts") {
    const auto s = make_stream("--frames 3");
    const auto r = sh("cat " + s + " | " + kConvert + " info");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("records   22 in 3 frames") != std::string::npos);
    CHECK(r.out.find("memory-mapped") == std::string::npos);
}

TEST_CASE("a truncated stream: report up to the last good record, one error line, exit 3") {
    const auto s = make_stream("--frames 3");
    // Record sizes of the fixture (16x8 mono8 image = 64 + 128 bytes payload ...) are not needed:
    // cutting the end record off leaves every other record whole, ending 128 bytes before the end.
    const auto full = sh("stat -c %s " + s);
    const long size = std::stol(full.out);
    const auto r = sh("head -c " + std::to_string(size - 128) + " " + s + " | " + kConvert + " info");
    CHECK(r.exit_code == 3);
    CHECK(r.out.find("records   22 in 3 frames") != std::string::npos);
    CHECK(r.out.find("TRUNCATED: last good record ends at byte " + std::to_string(size - 128)) !=
          std::string::npos);
    CHECK(r.err ==
          "slam-convert: error: truncated stream: it ends after 22 records without an end record (at byte " +
              std::to_string(size - 128) + ")\n");
    const auto inside = sh("head -c 1000 " + s + " | " + kConvert + " info");
    CHECK(inside.exit_code == 3);
    CHECK(inside.err.find("slam-convert: error: truncated sensor-info record") == 0);
}

TEST_CASE("not a stream: empty input, text, wrong magic: exit 3 with one line") {
    for (const std::string input :
         {"printf ''", "printf 'timestamp tx ty tz\\n1 2 3 4\\n'", "head -c 5000 /dev/urandom"}) {
        CAPTURE(input);
        const auto r = sh(input + " | " + kConvert + " info");
        CHECK(r.exit_code == 3);
        CHECK(r.out.empty());
        CHECK(r.err.rfind("slam-convert: error: ", 0) == 0);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
}

TEST_CASE("missing files and bad options: exit 1 and 2") {
    auto r = sh(kConvert + " info -i /nonexistent.slf");
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("slam-convert: error: cannot open /nonexistent.slf") == 0);
    r = sh(kConvert + " info --no-such-flag");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("slam-convert: error: ") == 0);
    r = sh(kConvert);
    CHECK(r.exit_code == 2);
}

TEST_CASE("--help and --version on every subcommand") {
    auto r = sh(kConvert + " --help");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("info") != std::string::npos);
    r = sh(kConvert + " info --help");
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("--json") != std::string::npos);
    r = sh(kConvert + " --version");
    CHECK(r.exit_code == 0);
    CHECK(r.out.rfind("slam-convert ", 0) == 0);
}

TEST_CASE("binary streams are refused on a terminal unless --force") {
    // script(1) gives the command a pseudo-terminal for stdin and stdout.
    auto r = sh("script -qec '" + kConvert + " info' /dev/null");
    CHECK(r.exit_code == 2);
    CHECK(r.out.find("refusing to read a binary stream from a terminal") != std::string::npos);
    r = sh("script -qec '" + kFixture + " make' /dev/null");
    CHECK(r.exit_code == 2);
    CHECK(r.out.find("refusing to write a binary stream to a terminal") != std::string::npos);
}

TEST_CASE("a reader that goes away ends the writer quietly with 0") {
    const auto r =
        sh("set -o pipefail; " + kFixture +
           " make --frames 300 --width 640 --height 480 --points 20000 | head -c 1000 > /dev/null");
    CHECK(r.exit_code == 0);
    CHECK(r.err.empty());
}

TEST_CASE("a stage reading a truncated stream passes every good record on, and its output is truncated too") {
    const auto s = make_stream("--frames 3 --no-end");
    const auto r = sh(kFixture + " forward < " + s + " | " + kConvert + " info");
    CHECK(r.exit_code == 3); // info sees the truncated forward output
    CHECK(r.out.find("records   23 in 3 frames") !=
          std::string::npos); // 22 forwarded + the stage's provenance
    const auto forward = sh(kFixture + " forward < " + s + " > /dev/null");
    CHECK(forward.exit_code == 3);
    CHECK(forward.err.find("stream-fixture: error: truncated stream") == 0);
}
