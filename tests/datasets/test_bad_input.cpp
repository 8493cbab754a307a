// Bad inputs through the tool: one error line naming the file, exit 1, and a stream without its end record.
#include "support.hpp"

#include <algorithm>
#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

using namespace slamfuse;
namespace fs = std::filesystem;

namespace {

struct Outcome {
    int code;
    std::string err;
    int info_code; // slam-convert info on what was written: 3 = truncated (no end record)
};

Outcome run_convert(const std::string& args) {
    const std::string out = test::temp_dir() + "/out.slf";
    const auto r = test::sh(test::bin("slam-convert") + " " + args + " -o " + out);
    const auto info = test::sh(test::bin("slam-convert") + " info -i " + out);
    return {r.exit_code, r.err, info.exit_code};
}

void expect_failure(const Outcome& o, const std::string& names) {
    CAPTURE(o.err);
    CHECK(o.code == 1);
    CHECK(o.err.rfind("slam-convert: error: ", 0) == 0);
    CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
    CHECK(o.err.find(names) != std::string::npos);
    CHECK(o.info_code == 3); // never passed off as complete
}

/// A TUM folder of the first `n` teddy frames, with the image folders linked.
std::string small_tum(int n) {
    const std::string src = test::data_dir("tum/rgbd_dataset_freiburg3_teddy");
    const std::string dir = test::temp_dir() + "/rgbd_dataset_freiburg3_small";
    fs::create_directories(dir);
    fs::create_directory_symlink(fs::absolute(src + "/rgb"), dir + "/rgb");
    fs::create_directory_symlink(fs::absolute(src + "/depth"), dir + "/depth");
    for (const char* f : {"rgb.txt", "depth.txt"})
        test::sh("head -n " + std::to_string(3 + n) + " " + src + "/" + f + " > " + dir + "/" + f);
    return dir;
}

std::string small_raw_kitti() {
    const std::string src = test::data_dir("kitti/raw/2011_09_26");
    const std::string date = test::temp_dir() + "/2011_09_26";
    const std::string drive = date + "/2011_09_26_drive_0013_sync";
    fs::create_directories(drive);
    for (const char* f : {"calib_cam_to_cam.txt", "calib_imu_to_velo.txt", "calib_velo_to_cam.txt"})
        fs::copy_file(src + "/" + f, date + "/" + f);
    for (const char* d : {"image_00", "oxts"})
        fs::copy(src + "/2011_09_26_drive_0013_sync/" + d, drive + "/" + d, fs::copy_options::recursive);
    return drive;
}

} // namespace

TEST_CASE("bad input: a folder that does not exist") {
    expect_failure(run_convert("kitti /nonexistent/drive"), "/nonexistent/drive");
    expect_failure(run_convert("tum /nonexistent/tum"), "/nonexistent/tum");
    expect_failure(run_convert("euroc /nonexistent/euroc"), "/nonexistent/euroc");
}

TEST_CASE("bad input: tum rgb.txt lists an image that is missing") {
    const std::string dir = small_tum(5);
    test::sh("echo '1341841900.000000 rgb/missing.png' >> " + dir + "/rgb.txt");
    expect_failure(run_convert("tum " + dir), "rgb/missing.png");
}

TEST_CASE("bad input: tum image that is not a PNG, records before it still arrive") {
    const std::string dir = small_tum(5);
    const std::string bad = dir + "/rgbbad";
    fs::create_directories(bad);
    std::ofstream(bad + "/x.png") << "not a png";
    // Keep the 5 good frames, then a sixth RGB frame (paired with the 6th depth) that is garbage.
    test::sh("head -n 9 " + test::data_dir("tum/rgbd_dataset_freiburg3_teddy/depth.txt") + " > " + dir +
             "/depth.txt");
    test::sh("sed -n 9p " + test::data_dir("tum/rgbd_dataset_freiburg3_teddy/rgb.txt") +
             " | awk '{print $1\" rgbbad/x.png\"}' >> " + dir + "/rgb.txt");
    const std::string out = test::temp_dir() + "/partial.slf";
    const auto r = test::sh(test::bin("slam-convert") + " tum " + dir + " -o " + out);
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("rgbbad/x.png: unreadable image") != std::string::npos);
    auto info = test::sh(test::bin("slam-convert") + " info --json -i " + out);
    CHECK(info.exit_code == 3);
    std::erase_if(info.out, [](char ch) { return ch == ' ' || ch == '\n'; }); // compact or pretty JSON alike
    CHECK(info.out.find("\"complete\":false") != std::string::npos);
    CHECK(info.out.find("\"frames\":5") != std::string::npos); // the five good frames went out
}

/// small_tum(5) with a sixth RGB frame (paired with the sixth depth) whose PNG is teddy's own ninth, changed
/// by `damage` (the file's bytes in, the bytes to write out).
std::string tum_with_damaged_png(const std::function<std::string(std::string)>& damage) {
    const std::string dir = small_tum(5);
    const std::string teddy = test::data_dir("tum/rgbd_dataset_freiburg3_teddy");
    fs::create_directories(dir + "/rgbbad");
    test::sh("head -n 9 " + teddy + "/depth.txt > " + dir + "/depth.txt");
    const std::string line = test::sh("sed -n 9p " + teddy + "/rgb.txt").out; // "stamp rgb/NAME.png"
    std::ifstream in(teddy + "/" + line.substr(line.find(' ') + 1, line.find('\n') - line.find(' ') - 1),
                     std::ios::binary);
    REQUIRE(in);
    std::ofstream(dir + "/rgbbad/x.png", std::ios::binary)
        << damage(std::string(std::istreambuf_iterator<char>(in), {}));
    std::ofstream(dir + "/rgb.txt", std::ios::app) << line.substr(0, line.find(' ')) << " rgbbad/x.png\n";
    return dir;
}

TEST_CASE("bad input: a real PNG with a flipped byte or cut short is one error line, not libpng's too") {
    // A byte in the middle of the file lies in an IDAT chunk (the image data is nearly all of a PNG);
    // flipping it breaks that chunk's CRC-32. libpng itself would print "libpng error: IDAT: CRC error".
    const std::string flipped = tum_with_damaged_png([](std::string png) {
        png[png.size() / 2] = static_cast<char>(~png[png.size() / 2]);
        return png;
    });
    const Outcome crc = run_convert("tum " + flipped);
    expect_failure(crc, "rgbbad/x.png: corrupt PNG: chunk IDAT at byte ");
    CHECK(crc.err.find(": CRC mismatch") != std::string::npos);
    CHECK(crc.err.find("libpng") == std::string::npos);

    // Cut to its first 1000 bytes: the signature (8), IHDR (25), then at byte 33 the first IDAT chunk, of
    // 8192 bytes of data (read off the file with a separate script), runs past the end.
    const std::string cut = tum_with_damaged_png([](std::string png) { return png.substr(0, 1000); });
    const Outcome short_file = run_convert("tum " + cut);
    expect_failure(
        short_file,
        "rgbbad/x.png: corrupt PNG: chunk IDAT at byte 33 runs past the end of the file (1000 bytes)");
}

TEST_CASE("bad input: tum with no depth near any RGB image, and an unknown camera") {
    const std::string dir = small_tum(3);
    test::sh("printf '# x\\n# y\\n# z\\n1.0 depth/1341841873.405990.png\\n' > " + dir + "/depth.txt");
    expect_failure(run_convert("tum " + dir), "depth.txt");
    const std::string other = test::temp_dir() + "/my_room";
    fs::create_directories(other);
    fs::copy(dir, other, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    test::sh("cp " + test::data_dir("tum/rgbd_dataset_freiburg3_teddy/depth.txt") + " " + other +
             "/depth.txt");
    expect_failure(run_convert("tum " + other), "--camera");
}

TEST_CASE("bad input: kitti timestamps that do not match the frames, a missing calib file, a short scan") {
    std::string drive = small_raw_kitti();
    test::sh("sed -i '$d' " + drive + "/image_00/timestamps.txt");
    expect_failure(run_convert("kitti " + drive), "image_00/timestamps.txt");

    drive = small_raw_kitti();
    fs::remove(fs::path(drive).parent_path() / "calib_velo_to_cam.txt");
    expect_failure(run_convert("kitti " + drive), "calib_velo_to_cam.txt");

    drive = small_raw_kitti();
    fs::remove(drive + "/oxts/data/0000000005.txt");
    expect_failure(run_convert("kitti " + drive), "0000000005.txt");

    drive = small_raw_kitti();
    fs::create_directories(drive + "/velodyne_points/data");
    test::sh(
        "head -n 40 " +
        test::data_dir("kitti/raw/2011_09_26/2011_09_26_drive_0013_sync/velodyne_points/timestamps.txt") +
        " > " + drive + "/velodyne_points/timestamps.txt");
    for (int i = 0; i < 40; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/%010d.bin", i);
        std::ofstream(drive + "/velodyne_points/data" + name) << std::string(i == 3 ? 17 : 32, '\0');
    }
    expect_failure(run_convert("kitti " + drive), "0000000003.bin");
}

TEST_CASE("bad input: kitti odometry poses that do not match the frames") {
    const std::string root = test::temp_dir() + "/dataset";
    fs::create_directories(root + "/sequences");
    fs::create_directories(root + "/poses");
    fs::copy(test::data_dir("kitti/odometry/dataset/sequences/03"), root + "/sequences/03",
             fs::copy_options::recursive);
    test::sh("head -n 4 " + test::data_dir("kitti/odometry/dataset/poses/03.txt") + " > " + root +
             "/poses/03.txt");
    expect_failure(run_convert("kitti " + root + "/sequences/03"), "poses/03.txt");
}

TEST_CASE("bad input: euroc left and right cameras that disagree, a broken sensor.yaml") {
    const std::string src = test::data_dir("euroc/V1_01_easy/mav0");
    std::string dir = test::temp_dir() + "/mav0";
    fs::copy(src, dir, fs::copy_options::recursive);
    test::sh("sed -i '$d' " + dir + "/cam1/data.csv");
    expect_failure(run_convert("euroc " + dir), "cam1/data.csv");

    dir = test::temp_dir() + "/mav0";
    fs::copy(src, dir, fs::copy_options::recursive);
    test::sh("sed -i 's/^intrinsics.*/intrinsics: [1, 2]/' " + dir + "/cam0/sensor.yaml");
    expect_failure(run_convert("euroc " + dir), "cam0/sensor.yaml");
}

TEST_CASE("missing ground truth is allowed and reported") {
    const std::string dir = small_tum(4);
    const auto r =
        test::sh(test::bin("slam-convert") + " tum " + dir + " -o " + test::temp_dir() + "/ok.slf");
    CHECK(r.exit_code == 0);
    CHECK(r.err.find("warning: ") != std::string::npos);
    CHECK(r.err.find("groundtruth.txt: missing") != std::string::npos);
}
