// TUM RGB-D fr3/teddy: association against associate.py's rule (tests/datasets/associate.py), counts,
// intrinsics, depth scale, ground truth first and last poses against groundtruth.txt.
#include "datasets/readers/tum/tum.hpp"
#include "helpers.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <sstream>

using namespace slamfuse;

namespace {
const std::string kTeddy = "/tum/rgbd_dataset_freiburg3_teddy";
}

TEST_CASE("tum: fr3/teddy pairs as associate.py, fr3 intrinsics, depth scale 5000, all ground truth") {
    const std::string dir = test::data_dir(kTeddy);
    const auto c =
        test::convert([&](auto& ctx) { return datasets::convert_tum(test::tum_options(dir), ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == 157); // data README: 157 RGB-D pairs by associate.py's rule
    CHECK(c.info.extra.at("rgb_images") == "160");
    CHECK(c.info.extra.at("depth_images") == "158");
    const auto& rgb = c.sensor("rgb");
    const auto& depth = c.sensor("depth");
    CHECK(rgb.intrinsics == std::array<double, 4>{535.4, 539.2, 320.1, 247.6});
    CHECK(rgb.format == stream::PixelFormat::Rgb8);
    CHECK(depth.format == stream::PixelFormat::Depth16);
    CHECK(depth.depth_scale == 5000);
    CHECK(depth.members == std::vector<std::uint16_t>{rgb.id});

    const auto py =
        test::sh("python3 " SLAMFUSE_TEST_SCRIPTS "/associate.py " + dir + "/rgb.txt " + dir + "/depth.txt");
    REQUIRE(py.exit_code == 0);
    std::istringstream lines(py.out);
    const auto rgb_recs = c.of(stream::RecordType::Image, rgb.id);
    const auto depth_recs = c.of(stream::RecordType::Depth, depth.id);
    REQUIRE(rgb_recs.size() == 157);
    REQUIRE(depth_recs.size() == 157);
    std::size_t f = 0;
    for (std::string a, b; lines >> a >> b; ++f) {
        REQUIRE(f < 157);
        CHECK(rgb_recs[f]->meta.stamp_ns == test::seconds_text_to_ns(a));
        CHECK(depth_recs[f]->meta.stamp_ns == test::seconds_text_to_ns(b));
        CHECK(rgb_recs[f]->meta.frame_id == f);
        CHECK(depth_recs[f]->meta.frame_id == f);
    }
    CHECK(f == 157);
    const auto d = test::image_of(*depth_recs[0]);
    CHECK(d.width == 640);
    CHECK(d.depth_scale == 5000);
    // Teddy is about a metre or two away: the median-ish depth in the image centre, in metres.
    const auto* px = reinterpret_cast<const std::uint16_t*>(d.data + d.stride * 240) + 320;
    CHECK(*px / 5000.0 > 0.3);
    CHECK(*px / 5000.0 < 5.0);

    // Ground truth: every pose of groundtruth.txt, the first and last equal to it.
    const auto gt = c.of(stream::RecordType::GroundTruthPose, c.sensor("groundtruth").id);
    const auto rows = test::text_rows(dir + "/groundtruth.txt");
    REQUIRE(rows.size() == 540);
    REQUIRE(gt.size() == 540);
    for (std::size_t k : {std::size_t{0}, std::size_t{539}}) {
        const auto p = test::pose_of(*gt[k]).pose;
        CHECK(gt[k]->meta.stamp_ns == test::seconds_text_to_ns(rows[k][0]));
        for (int i = 0; i < 3; ++i)
            CHECK(p.t[i] == doctest::Approx(std::stod(rows[k][1 + i])));
        // Same rotation: q or -q.
        const double sign = p.q[3] * std::stod(rows[k][7]) < 0 ? -1 : 1;
        for (int i = 0; i < 4; ++i)
            CHECK(sign * p.q[i] == doctest::Approx(std::stod(rows[k][4 + i])).epsilon(1e-3));
    }
    // Poses go with the frames they precede: every pose's stamp is at most its frame's RGB stamp.
    for (const auto* r : gt)
        if (r->meta.stamp_ns <= rgb_recs.back()->meta.stamp_ns)
            REQUIRE(r->meta.stamp_ns <= rgb_recs[r->meta.frame_id]->meta.stamp_ns);
}

TEST_CASE("tum: a camera file overrides the folder name, an unknown folder needs one") {
    const std::string dir = test::temp_dir();
    const std::string cam = dir + "/cam.txt";
    test::sh("echo '500 501 320 240 0.1 0.2 0.3 0.4 0.5' > " + cam);
    const auto c = datasets::read_tum_camera(cam);
    CHECK(c.intrinsics == std::array<double, 4>{500, 501, 320, 240});
    CHECK(c.distortion == std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5});
    CHECK(datasets::tum_camera_from_name("/x/rgbd_dataset_freiburg1_xyz")->intrinsics[0] == 517.3);
    CHECK(datasets::tum_camera_from_name("/x/rgbd_dataset_freiburg2_desk/")->intrinsics[0] == 520.9);
    CHECK_FALSE(datasets::tum_camera_from_name("/x/my_room").has_value());
}
