// SLAMFuse's camera filters on known images, expected values by hand (or from a separate python3 cv2 run,
// noted where used); on real frames against tests/fuzz/reference_slamfuse.py; and a SLAMFuse config
// through the stage on the sample stream.
#include "fuzz/camera.hpp"
#include "fuzz/config.hpp"
#include "helpers.hpp"
#include "sample_streams.hpp"
#include "stream/sha256.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

using namespace slamfuse;

namespace {

cv::Mat row(std::initializer_list<int> values) {
    cv::Mat m(1, static_cast<int>(values.size()), CV_8U);
    int i = 0;
    for (int v : values)
        m.at<std::uint8_t>(0, i++) = static_cast<std::uint8_t>(v);
    return m;
}

std::vector<int> pixels(const cv::Mat& m) {
    std::vector<int> out;
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols * m.channels(); ++x)
            out.push_back(m.ptr<std::uint8_t>(y)[x]);
    return out;
}

cv::Mat apply(const std::string& kind, const fuzz::Values& v, const cv::Mat& src, std::uint64_t seed = 1) {
    cv::Mat dst;
    fuzz::perturb_camera(kind, v, src, dst, seed);
    return dst;
}

} // namespace

TEST_CASE("fuzz slamfuse filters: brightness +50 adds 50 and saturates at 255") {
    const auto out = apply("brightness", {{"delta", 50}}, row({0, 100, 205, 206, 250, 255}));
    CHECK(pixels(out) == std::vector<int>{50, 150, 255, 255, 255, 255});
}

TEST_CASE("fuzz slamfuse filters: contrast C = 100, F = 259 * 355 / (255 * 159) = 2.2677272") {
    // F (I - 128) + 128: I = 100 -> 64.504 -> 65; 140 -> 155.213 -> 155; 180 -> 245.922 -> 246; 0, 60 clip to
    // 0; 200, 255 clip to 255; 128 stays.
    const auto out = apply("contrast", {{"c", 100}}, row({0, 60, 100, 128, 140, 180, 200, 255}));
    CHECK(pixels(out) == std::vector<int>{0, 0, 65, 128, 155, 246, 255, 255});
}

TEST_CASE("fuzz slamfuse filters: blur k = 3 is a 3 x 3 box mean (edges reflected, as cv::blur)") {
    cv::Mat img(4, 4, CV_8U);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x)
            img.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(10 + 10 * x + 40 * y);
    // Interior by hand: (1, 1) = (10+20+30+50+60+70+90+100+110) / 9 = 60; (2, 1) = 630 / 9 = 70. The whole
    // image from python3: cv2.blur(img, (3, 3)).
    const auto out = apply("blur", {{"k", 3}}, img);
    CHECK(pixels(out) ==
          std::vector<int>{43, 47, 57, 60, 57, 60, 70, 73, 97, 100, 110, 113, 110, 113, 123, 127});
}

TEST_CASE(
    "fuzz slamfuse filters: noise is drawn into 8 bits, so it only brightens; the seed fixes the bytes") {
    const cv::Mat grey(64, 64, CV_8U, cv::Scalar(100));
    const auto a = apply("slamfuse_noise", {{"mean", 0}, {"stddev", 20}}, grey, 7);
    std::size_t darker = 0, same = 0;
    double sum = 0;
    for (int v : pixels(a)) {
        darker += v < 100;
        same += v == 100;
        sum += v;
    }
    CHECK(darker == 0);
    // a draw below 0.5 rounds to 0 or below, stored as 0: P = Phi(0.5 / 20) = 0.51
    CHECK(same > 0.45 * 64 * 64);
    CHECK(same < 0.57 * 64 * 64);
    // E[max(0, N(0, 20))] = 20 / sqrt(2 pi) = 7.98
    CHECK(sum / (64 * 64) - 100 == doctest::Approx(7.98).epsilon(0.08));
    CHECK(pixels(apply("slamfuse_noise", {{"mean", 0}, {"stddev", 20}}, grey, 7)) == pixels(a));
    CHECK(pixels(apply("slamfuse_noise", {{"mean", 0}, {"stddev", 20}}, grey, 8)) != pixels(a));
    // every draw negative: nothing changes; the native noise darkens instead
    CHECK(pixels(apply("slamfuse_noise", {{"mean", -100}, {"stddev", 10}}, grey)) == pixels(grey));
    CHECK(pixels(apply("noise", {{"mean", -100}, {"stddev", 10}}, grey)) != pixels(grey));
    const cv::Mat bright(8, 8, CV_8UC3, cv::Scalar(200, 200, 200));
    for (int v : pixels(apply("slamfuse_noise", {{"mean", 100}, {"stddev", 10}}, bright)))
        CHECK(v == 255);
}

TEST_CASE("fuzz slamfuse filters: real TUM and EuRoC frames give the bytes of reference_slamfuse.py "
          "(OpenCV's blur and seeded randn, float brightness and contrast in numpy)") {
    std::ifstream in(std::string(SLAMFUSE_SOURCE_DIR) + "/tests/fuzz/reference_slamfuse.json");
    REQUIRE(in);
    const auto ref = nlohmann::json::parse(in);
    test::require_data({"tum/rgbd_dataset_freiburg3_teddy", "euroc/V1_01_easy"});
    for (const auto& c : ref["cases"]) {
        INFO(c["image"].get<std::string>() << " " << c["filters"].dump() << " " << c["settings"].dump());
        const int channels = c["channels"].get<int>();
        const cv::Mat image = cv::imread(test::data_dir() + "/" + c["image"].get<std::string>(),
                                         channels == 1 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
        REQUIRE(!image.empty());
        // the filters as slam-fuzz reads them from a SLAMFuse config, then applied in order
        const nlohmann::json config = {
            {"frames",
             {{{"id", 1}, {"camera", c["filters"]}, {"sensor_settings", {{"camera", c["settings"]}}}}}}};
        const fuzz::Config parsed = fuzz::parse_config(config.dump());
        REQUIRE(parsed.rules.size() == 1);
        cv::Mat out = image.clone();
        for (const auto& p : parsed.rules[0].perturb) {
            fuzz::Values v;
            for (const auto& [name, param] : p.params)
                v[name] = param.value;
            cv::Mat next;
            fuzz::perturb_camera(p.kind, v, out, next, c["seed"].get<std::uint64_t>());
            out = next;
        }
        REQUIRE(out.isContinuous());
        const auto& crop = c["crop"];
        const cv::Mat part = out(cv::Rect(crop["x"].get<int>(), crop["y"].get<int>(),
                                          crop["width"].get<int>(), crop["height"].get<int>()))
                                 .clone();
        static const char* hex = "0123456789abcdef";
        std::string got;
        for (std::size_t i = 0; i < part.total() * part.elemSize(); ++i) {
            got += hex[part.data[i] >> 4];
            got += hex[part.data[i] & 15];
        }
        CHECK(got == crop["hex"].get<std::string>());
        CHECK(stream::sha256_hex(out.data, out.total() * out.elemSize()) == c["sha256"].get<std::string>());
    }
}

TEST_CASE("fuzz slamfuse filters: a SLAMFuse config through the stage: its id 2 is our frame 1") {
    test::SampleSpec spec;
    spec.frames = 4;
    const auto records = test::read_records(test::fuzz_bytes(
        R"({"frames": [{"id": 2, "camera": ["brightness"], "sensor_settings": {"camera": {"brightness": 200}}}]})",
        test::sample_bytes(spec)));
    int perturbed = 0;
    for (const auto& r :
         test::of_sensor(records, test::kCamera, static_cast<std::uint32_t>(stream::RecordType::Image))) {
        const auto image = stream::decode<stream::Image>(r.view());
        const auto f = static_cast<std::uint32_t>(r.header.frame_id);
        const int delta = f == 1 ? 200 : 0;
        perturbed += delta != 0;
        int wrong = 0;
        for (std::uint32_t y = 0; y < image.height; ++y)
            for (std::uint32_t x = 0; x < image.width; ++x)
                wrong +=
                    image.data[y * image.stride + x] != std::min(255, test::sample_pixel(f, x, y) + delta);
        CHECK(wrong == 0);
    }
    CHECK(perturbed == 1);
}
