// Camera perturbations on real images (TUM, EuRoC, KITTI), checked against values computed here.
#include "fuzz/camera.hpp"
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace slamfuse;

namespace {

struct RealImage {
    std::string name;
    std::string path;
};
std::vector<RealImage> real_images() {
    test::require_data({"tum/rgbd_dataset_freiburg3_teddy", "euroc/V1_01_easy",
                        "kitti/raw/2011_09_26/2011_09_26_drive_0013_sync"});
    const std::string d = test::data_dir();
    return {{"tum", d + "/tum/rgbd_dataset_freiburg3_teddy/rgb/1341841873.405959.png"},
            {"euroc", d + "/euroc/V1_01_easy/mav0/cam0/data/1403715274312143104.png"},
            {"kitti", d + "/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync/image_00/data/0000000000.png"}};
}
cv::Mat load(const std::string& path, int flags = cv::IMREAD_GRAYSCALE) {
    cv::Mat m = cv::imread(path, flags);
    REQUIRE_MESSAGE(!m.empty(), "cannot read " << path << " (set SLAM_DATA)");
    return m;
}
cv::Mat apply(const std::string& kind, const fuzz::Values& v, const cv::Mat& src, std::uint64_t seed = 1) {
    cv::Mat dst;
    fuzz::perturb_camera(kind, v, src, dst, seed);
    REQUIRE(dst.size() == src.size());
    REQUIRE(dst.type() == src.type());
    return dst;
}

/// Tenengrad with a hand-written 3x3 Sobel: mean over interior pixels of sqrt(gx^2 + gy^2).
double tenengrad(const cv::Mat& g) {
    double sum = 0;
    for (int y = 1; y + 1 < g.rows; ++y)
        for (int x = 1; x + 1 < g.cols; ++x) {
            auto p = [&](int dx, int dy) { return static_cast<double>(g.at<std::uint8_t>(y + dy, x + dx)); };
            const double gx = (p(1, -1) + 2 * p(1, 0) + p(1, 1)) - (p(-1, -1) + 2 * p(-1, 0) + p(-1, 1));
            const double gy = (p(-1, 1) + 2 * p(0, 1) + p(1, 1)) - (p(-1, -1) + 2 * p(0, -1) + p(1, -1));
            sum += std::sqrt(gx * gx + gy * gy);
        }
    return sum / (double(g.cols - 2) * (g.rows - 2));
}

/// Mean absolute horizontal and vertical differences.
std::pair<double, double> gradient_energy(const cv::Mat& g) {
    double h = 0, v = 0;
    for (int y = 0; y + 1 < g.rows; ++y)
        for (int x = 0; x + 1 < g.cols; ++x) {
            h += std::abs(g.at<std::uint8_t>(y, x + 1) - g.at<std::uint8_t>(y, x));
            v += std::abs(g.at<std::uint8_t>(y + 1, x) - g.at<std::uint8_t>(y, x));
        }
    return {h, v};
}

} // namespace

TEST_CASE("fuzz camera: brightness +50 raises every unsaturated pixel by exactly 50, the rest to 255") {
    for (const auto& img : real_images()) {
        CAPTURE(img.name);
        const cv::Mat in = load(img.path);
        const cv::Mat out = apply("brightness", {{"delta", 50}}, in);
        double in_sum = 0, out_sum = 0;
        std::size_t unsaturated = 0, saturated = 0, wrong = 0;
        for (int y = 0; y < in.rows; ++y)
            for (int x = 0; x < in.cols; ++x) {
                const int a = in.at<std::uint8_t>(y, x), b = out.at<std::uint8_t>(y, x);
                if (a <= 205) {
                    ++unsaturated;
                    in_sum += a;
                    out_sum += b;
                    wrong += b != a + 50;
                } else {
                    ++saturated;
                    wrong += b != 255;
                }
            }
        CHECK(wrong == 0);
        REQUIRE(unsaturated > 0);
        CHECK(out_sum / unsaturated - in_sum / unsaturated == doctest::Approx(50.0));
        const cv::Mat darker = apply("brightness", {{"delta", -255}}, in);
        CHECK(cv::countNonZero(darker) == 0);
    }
}

TEST_CASE("fuzz camera: contrast follows SLAMFuse's F = 259 (C + 255) / (255 (259 - C)) on every pixel") {
    const cv::Mat in = load(real_images()[0].path);
    for (double c : {-200.0, -50.0, 0.0, 64.0, 200.0}) {
        CAPTURE(c);
        const double f = 259.0 * (c + 255.0) / (255.0 * (259.0 - c));
        const cv::Mat out = apply("contrast", {{"c", c}}, in);
        int worst = 0;
        for (int y = 0; y < in.rows; ++y)
            for (int x = 0; x < in.cols; ++x) {
                const double want =
                    std::clamp(std::nearbyint(f * (in.at<std::uint8_t>(y, x) - 128.0) + 128.0), 0.0, 255.0);
                worst = std::max(worst, std::abs(int(want) - out.at<std::uint8_t>(y, x)));
            }
        CHECK(worst == 0);
    }
}

TEST_CASE("fuzz camera: gamma, over-exposure and vignetting follow their formulas") {
    const cv::Mat in = load(real_images()[1].path);
    const cv::Mat g = apply("gamma", {{"gamma", 2.2}}, in);
    const cv::Mat e = apply("overexposure", {{"gain", 1.8}}, in);
    const cv::Mat v = apply("vignetting", {{"strength", 0.6}}, in);
    const double cx = (in.cols - 1) / 2.0, cy = (in.rows - 1) / 2.0;
    int worst_g = 0, worst_e = 0, worst_v = 0;
    for (int y = 0; y < in.rows; y += 3)
        for (int x = 0; x < in.cols; x += 3) {
            const double i = in.at<std::uint8_t>(y, x);
            worst_g = std::max(
                worst_g, std::abs(int(std::lround(255 * std::pow(i / 255, 2.2))) - g.at<std::uint8_t>(y, x)));
            worst_e = std::max(
                worst_e, std::abs(int(std::min(255.0, std::round(1.8 * i))) - e.at<std::uint8_t>(y, x)));
            const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (cx * cx + cy * cy);
            worst_v =
                std::max(worst_v, std::abs(int(std::lround(i * (1 - 0.6 * r2))) - v.at<std::uint8_t>(y, x)));
        }
    CHECK(worst_g <= 1);
    CHECK(worst_e <= 1);
    CHECK(worst_v <= 1);
}

TEST_CASE("fuzz camera: box blur is the k x k mean, and Tenengrad sharpness falls monotonically with k") {
    for (const auto& img : real_images()) {
        CAPTURE(img.name);
        const cv::Mat in = load(img.path);
        CHECK(cv::norm(apply("blur", {{"k", 1}}, in), in, cv::NORM_INF) == 0);
        const cv::Mat b3 = apply("blur", {{"k", 3}}, in);
        for (auto [x, y] : {std::pair{100, 100}, std::pair{200, 150}, std::pair{300, 200}}) {
            double sum = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    sum += in.at<std::uint8_t>(y + dy, x + dx);
            CHECK(std::abs(b3.at<std::uint8_t>(y, x) - sum / 9) <= 0.5 + 1e-9);
        }
        double previous = tenengrad(in);
        for (int k = 2; k <= 10; ++k) {
            const double t = tenengrad(apply("blur", {{"k", k}}, in));
            CAPTURE(k);
            CHECK(t < previous);
            previous = t;
        }
    }
}

TEST_CASE("fuzz camera: Gaussian blur, defocus and down-scaling lower sharpness monotonically") {
    const cv::Mat in = load(real_images()[2].path);
    for (const auto& [kind, param, values] :
         {std::tuple{"gaussian_blur", "sigma", std::vector<double>{0.5, 1, 2, 4}},
          std::tuple{"defocus", "radius", std::vector<double>{1, 2, 4, 8}},
          std::tuple{"downscale", "factor", std::vector<double>{1.5, 2, 4, 8}}}) {
        CAPTURE(kind);
        double previous = tenengrad(in);
        for (double value : values) {
            const double t = tenengrad(apply(kind, {{param, value}}, in));
            CHECK(t < previous);
            previous = t;
        }
    }
}

TEST_CASE("fuzz camera: horizontal motion blur smooths along x far more than along y") {
    const cv::Mat in = load(real_images()[0].path);
    const auto [h0, v0] = gradient_energy(in);
    const auto [h1, v1] = gradient_energy(apply("motion_blur", {{"length", 15}, {"angle_deg", 0}}, in));
    const auto [h2, v2] = gradient_energy(apply("motion_blur", {{"length", 15}, {"angle_deg", 90}}, in));
    CHECK(h1 / h0 < 0.75 * (v1 / v0));
    CHECK(v2 / v0 < 0.75 * (h2 / h0));
}

TEST_CASE(
    "fuzz camera: Gaussian noise has the asked mean and standard deviation, salt and pepper its fraction") {
    const cv::Mat in = load(real_images()[1].path);
    const cv::Mat out = apply("noise", {{"mean", 3}, {"stddev", 10}}, in, 99);
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (int y = 0; y < in.rows; ++y)
        for (int x = 0; x < in.cols; ++x) {
            const int a = in.at<std::uint8_t>(y, x);
            if (a < 60 || a > 195) continue; // far from saturation
            const double d = out.at<std::uint8_t>(y, x) - a;
            sum += d;
            sum2 += d * d;
            ++n;
        }
    REQUIRE(n > 10000);
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    CHECK(mean == doctest::Approx(3).epsilon(0.05));
    CHECK(sd == doctest::Approx(std::sqrt(100 + 1.0 / 12)).epsilon(0.03)); // N(3, 10) rounded to integers

    const cv::Mat sp = apply("salt_pepper", {{"fraction", 0.05}, {"salt", 0.5}}, in, 5);
    std::size_t white = 0, black = 0, changed = 0;
    for (int y = 0; y < in.rows; ++y)
        for (int x = 0; x < in.cols; ++x) {
            const int b = sp.at<std::uint8_t>(y, x);
            if (b != in.at<std::uint8_t>(y, x)) {
                ++changed;
                white += b == 255;
                black += b == 0;
            }
        }
    CHECK(changed == white + black);
    CHECK(double(white + black) / in.total() == doctest::Approx(0.05).epsilon(0.05));
    CHECK(double(white) / (white + black) == doctest::Approx(0.5).epsilon(0.05));
}

TEST_CASE("fuzz camera: JPEG artefacts grow as quality falls, occlusion paints square patches") {
    const cv::Mat in = load(real_images()[0].path, cv::IMREAD_COLOR);
    const double high = cv::PSNR(in, apply("jpeg", {{"quality", 90}}, in));
    const double low = cv::PSNR(in, apply("jpeg", {{"quality", 5}}, in));
    CHECK(high > low + 5);
    CHECK(low < 35);

    const cv::Mat g = load(real_images()[1].path);
    const cv::Mat occ = apply("occlusion", {{"count", 1}, {"size", 0.25}, {"value", 0}}, g, 3);
    const int side = int(std::lround(0.25 * std::min(g.cols, g.rows)));
    cv::Mat diff;
    cv::compare(occ, g, diff, cv::CMP_NE);
    CHECK(cv::countNonZero(occ == 0) >= side * side);
    CHECK(cv::countNonZero(diff) <= side * side);
    const cv::Rect box = cv::boundingRect(diff);
    CHECK(box.width <= side);
    CHECK(box.height <= side);
}

TEST_CASE("fuzz camera: colour images and the same bytes whatever the number of threads") {
    const cv::Mat in = load(real_images()[0].path, cv::IMREAD_COLOR);
    const int before = cv::getNumThreads();
    // Many threads first: TBB keeps the first limit a process sets.
    cv::setNumThreads(4);
    const cv::Mat four = apply("noise", {{"mean", 0}, {"stddev", 20}}, in, 11);
    const cv::Mat sp4 = apply("salt_pepper", {{"fraction", 0.1}, {"salt", 0.5}}, in, 11);
    cv::setNumThreads(1);
    const cv::Mat one = apply("noise", {{"mean", 0}, {"stddev", 20}}, in, 11);
    const cv::Mat sp1 = apply("salt_pepper", {{"fraction", 0.1}, {"salt", 0.5}}, in, 11);
    cv::setNumThreads(before);
    CHECK(cv::norm(one, four, cv::NORM_INF) == 0);
    CHECK(cv::norm(sp1, sp4, cv::NORM_INF) == 0);
    CHECK(cv::norm(one, apply("noise", {{"mean", 0}, {"stddev", 20}}, in, 12), cv::NORM_INF) > 0);
}
