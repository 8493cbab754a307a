// PCD scans through PCL's reader (module "pcd"): files in the three encodings written by reference_pcd.py
// from the format's definition (its own LZF for binary_compressed), read by slam-convert; KITTI scans
// exported as PCD, checked byte by byte by the same script and read back through PCL.
#include "helpers.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace slamfuse;
using stream::RecordType;
namespace fs = std::filesystem;

namespace {

const std::string kScript = "python3 " SLAMFUSE_TEST_SCRIPTS "/reference_pcd.py";

struct Expected {
    int scan;
    std::int64_t stamp;
    stream::Point point;
};

std::vector<Expected> parse_expected(const std::string& text) {
    std::vector<Expected> out;
    std::istringstream in(text);
    for (Expected e{}; in >> e.scan >> e.stamp >> e.point.x >> e.point.y >> e.point.z >> e.point.intensity >>
                       e.point.time >> e.point.ring;)
        out.push_back(e);
    return out;
}

} // namespace

TEST_CASE(
    "PCD through PCL: ascii then binary (doubles with padding and a u64 stamp) then binary_compressed") {
    const std::string dir = test::temp_dir() + "/pcd_encodings";
    const test::Run written = test::sh(kScript + " write " + dir);
    REQUIRE_MESSAGE(written.exit_code == 0, written.err);
    const std::vector<Expected> expected = parse_expected(written.out);
    REQUIRE(expected.size() == 38 + 46 + 52); // of 40, 47 and 54: one all-zero point each, a NaN in two

    const test::Run r = test::sh(test::bin("slam-convert") + " darpa-subt " + dir + " -o " + dir + "/s.slf");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    const test::Converted c = test::read_stream_file(dir + "/s.slf");
    REQUIRE(c.complete);
    const auto clouds = c.of(RecordType::PointCloud, c.sensor("pcd").id);
    REQUIRE(clouds.size() == 3);
    std::size_t e = 0;
    for (int scan = 0; scan < 3; ++scan) {
        const std::vector<stream::Point> points = test::points_of(*clouds[std::size_t(scan)]);
        CAPTURE(scan);
        for (const stream::Point& p : points) {
            REQUIRE(e < expected.size());
            const Expected& want = expected[e++];
            CHECK(want.scan == scan);
            CHECK(clouds[std::size_t(scan)]->meta.stamp_ns == want.stamp);
            CHECK(p.x == want.point.x);
            CHECK(p.y == want.point.y);
            CHECK(p.z == want.point.z);
            CHECK(p.intensity == want.point.intensity);
            CHECK(p.time == doctest::Approx(want.point.time).epsilon(1e-6));
            CHECK(p.ring == want.point.ring);
        }
    }
    CHECK(e == expected.size());
}

TEST_CASE("PCD: a truncated body and corrupt compressed data are one-line errors naming the file") {
    const std::string dir = test::temp_dir() + "/pcd_bad";
    REQUIRE(test::sh(kScript + " write " + dir).exit_code == 0);
    for (const auto& entry : fs::directory_iterator(dir + "/pcd")) {
        const std::string path = entry.path().string();
        const auto size = fs::file_size(path);
        fs::resize_file(path, size - 30); // the last points (ascii: a cut line) or compressed bytes
    }
    test::Run r = test::sh(test::bin("slam-convert") + " darpa-subt " + dir + " -o " + dir + "/s.slf");
    CHECK(r.exit_code == 1);
    CHECK(r.err.rfind("slam-convert: error: " + dir + "/pcd/", 0) == 0);
    // PCL's reason (it says it on stderr, and only warns of a cut ASCII line), in the one error line.
    CHECK(
        r.err.find(
            ".pcd: PCL: Possibly malformed PCD file: point number 40 has 3 elements, but should have 6\n") !=
        std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    for (const std::string scan : {"182590976", "282590976"}) { // then the binary, then the compressed one
        fs::remove(dir + "/pcd/1583836591_" + scan + ".pcd");
        r = test::sh(test::bin("slam-convert") + " darpa-subt " + dir + " -o " + dir + "/s.slf");
        CHECK(r.exit_code == 1);
        CHECK(r.err.find(": PCL: Corrupted PCD file. The file is smaller than expected!\n") !=
              std::string::npos);
    }
    // A text file that is no PCD: PCL's reader would crash on it (no fields); one error line instead.
    fs::remove_all(dir + "/pcd");
    fs::create_directories(dir + "/pcd");
    std::ofstream(dir + "/pcd/1.pcd") << "hello\n";
    r = test::sh(test::bin("slam-convert") + " darpa-subt " + dir + " -o " + dir + "/s.slf");
    CHECK(r.exit_code == 1);
    CHECK(r.err == "slam-convert: error: " + dir + "/pcd/1.pcd: not a PCD file (no FIELDS line)\n");
}

TEST_CASE("export --clouds: KITTI scans as binary PCD as the PCD spec says and read back through PCL") {
    const std::string drive = test::data_dir("kitti/raw/2011_09_26/2011_09_26_drive_0013_sync");
    const std::string dir = test::temp_dir() + "/pcd_export";
    fs::create_directories(dir);
    const std::string convert = test::bin("slam-convert");
    const test::Run converted = test::sh(convert + " kitti " + drive + " --no-images -o " + dir + "/s.slf");
    REQUIRE_MESSAGE(converted.exit_code == 0, converted.err);
    const test::Run r =
        test::sh(convert + " export -i " + dir + "/s.slf -o '' --clouds " + dir + "/out --frames 2:4");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    CHECK(r.err == "slam-convert: 3 clouds written to " + dir + "/out\n");
    const test::Run checked =
        test::sh(kScript + " check-export " + dir + "/out/velodyne " + drive + "/velodyne_points 2 4");
    REQUIRE_MESSAGE(checked.exit_code == 0, checked.err);

    // The folder is an extracted layout (velodyne/, stamps in the names): PCL's reader gives back every
    // point with a return, field for field.
    const test::Run back = test::sh(convert + " darpa-subt " + dir + "/out -o " + dir + "/back.slf");
    REQUIRE_MESSAGE(back.exit_code == 0, back.err);
    const test::Converted a = test::read_stream_file(dir + "/s.slf"),
                          b = test::read_stream_file(dir + "/back.slf");
    const auto before = a.of(RecordType::PointCloud, a.sensor("velodyne").id);
    const auto after = b.of(RecordType::PointCloud, b.sensor("velodyne").id);
    REQUIRE(after.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
        const auto& original = *before[k + 2];
        CHECK(after[k]->meta.stamp_ns == original.meta.stamp_ns);
        std::vector<stream::Point> want;
        for (const stream::Point& p : test::points_of(original))
            if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && (p.x || p.y || p.z))
                want.push_back({p.x, p.y, p.z, p.intensity, p.time, p.ring, 0});
        CHECK(want.size() > 100'000);
        CHECK(test::points_of(*after[k]) == want);
    }
}
