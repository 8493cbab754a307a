#include "fuzz/camera.hpp"

#include "fuzz/jpeg.hpp"
#include "fuzz/rng.hpp"

#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace slamfuse::fuzz {

namespace {

/// out = lut[in] per channel, for any per-intensity mapping f (saturated and rounded to nearest).
template <class F> void apply_lut(const cv::Mat& src, cv::Mat& dst, F f) {
    cv::Mat lut(1, 256, CV_8U);
    for (int i = 0; i < 256; ++i)
        lut.at<std::uint8_t>(i) = cv::saturate_cast<std::uint8_t>(f(static_cast<double>(i)));
    cv::LUT(src, lut, dst);
}

/// Runs body(row, rng) for every row in parallel, each row with its own generator derived from the seed.
template <class F> void rows_parallel(int rows, std::uint64_t seed, F body) {
    cv::parallel_for_(cv::Range(0, rows), [&](const cv::Range& range) {
        for (int y = range.start; y < range.end; ++y) {
            Rng rng(derive_seed(seed, {static_cast<std::uint64_t>(y)}));
            body(y, rng);
        }
    });
}

/// out = clamp(I + n), n ~ N(mean, stddev) per pixel and channel, drawn row by row from the seed.
void add_noise(const cv::Mat& src, cv::Mat& dst, double mean, double stddev, std::uint64_t seed) {
    dst.create(src.size(), src.type());
    const int n = src.cols * src.channels();
    rows_parallel(src.rows, seed, [&](int y, Rng& rng) {
        const std::uint8_t* in = src.ptr<std::uint8_t>(y);
        std::uint8_t* out = dst.ptr<std::uint8_t>(y);
        for (int i = 0; i < n; ++i)
            out[i] = cv::saturate_cast<std::uint8_t>(in[i] + rng.normal(mean, stddev));
    });
}

/// SLAMFuse's noise (CameraSensor::Enhance): cv::randn into an image of the source's 8-bit type, so each
/// draw is rounded and saturated (a negative one becomes 0), then a saturating add. cv::randn is
/// theRNG().fill(NORMAL); here the generator is OpenCV's own, seeded, so the bytes are those of
/// cv::setRNGSeed(seed) followed by SLAMFuse's two calls.
void randn_add(const cv::Mat& src, cv::Mat& dst, double mean, double stddev, std::uint64_t seed) {
    cv::Mat noise(src.size(), src.type());
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(mean), cv::Scalar::all(stddev));
    cv::add(src, noise, dst);
}

void salt_pepper(const cv::Mat& src, cv::Mat& dst, double fraction, double salt, std::uint64_t seed) {
    src.copyTo(dst);
    const int c = src.channels();
    rows_parallel(src.rows, seed, [&](int y, Rng& rng) {
        std::uint8_t* out = dst.ptr<std::uint8_t>(y);
        for (int x = 0; x < src.cols; ++x)
            if (rng.chance(fraction)) {
                const std::uint8_t v = rng.chance(salt) ? 255 : 0;
                for (int k = 0; k < c; ++k)
                    out[x * c + k] = v;
            }
    });
}

/// Normalised kernel of samples along a segment of `length` pixels at `angle_deg` through the centre.
cv::Mat motion_kernel(int length, double angle_deg) {
    const int size = length % 2 == 1 ? length : length + 1;
    cv::Mat k = cv::Mat::zeros(size, size, CV_32F);
    const double a = angle_deg * CV_PI / 180.0, c = size / 2;
    for (int i = 0; i < length; ++i) {
        const double t = i - (length - 1) / 2.0;
        const int x = static_cast<int>(std::lround(c + t * std::cos(a)));
        const int y = static_cast<int>(std::lround(c - t * std::sin(a)));
        k.at<float>(y, x) += 1.0f;
    }
    return k / cv::sum(k)[0];
}

/// Pillbox: 1 inside the disc x^2 + y^2 <= r^2, normalised.
cv::Mat disc_kernel(double radius) {
    const int r = static_cast<int>(std::ceil(radius));
    cv::Mat k = cv::Mat::zeros(2 * r + 1, 2 * r + 1, CV_32F);
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x)
            if (x * x + y * y <= radius * radius + 1e-9) k.at<float>(y + r, x + r) = 1.0f;
    return k / cv::sum(k)[0];
}

void occlude(const cv::Mat& src, cv::Mat& dst, int count, double size, double value, std::uint64_t seed) {
    src.copyTo(dst);
    Rng rng(seed);
    const int side = std::max(1, static_cast<int>(std::lround(size * std::min(src.cols, src.rows))));
    for (int i = 0; i < count; ++i) {
        const int x = static_cast<int>(rng.below(static_cast<std::uint64_t>(src.cols - side + 1)));
        const int y = static_cast<int>(rng.below(static_cast<std::uint64_t>(src.rows - side + 1)));
        dst(cv::Rect(x, y, side, side)).setTo(cv::Scalar::all(value));
    }
}

void vignette(const cv::Mat& src, cv::Mat& dst, double strength) {
    dst.create(src.size(), src.type());
    const double cx = (src.cols - 1) / 2.0, cy = (src.rows - 1) / 2.0, corner2 = cx * cx + cy * cy;
    const int c = src.channels();
    cv::parallel_for_(cv::Range(0, src.rows), [&](const cv::Range& range) {
        for (int y = range.start; y < range.end; ++y) {
            const std::uint8_t* in = src.ptr<std::uint8_t>(y);
            std::uint8_t* out = dst.ptr<std::uint8_t>(y);
            for (int x = 0; x < src.cols; ++x) {
                const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / std::max(corner2, 1.0);
                const double gain = 1.0 - strength * r2;
                for (int k = 0; k < c; ++k)
                    out[x * c + k] = cv::saturate_cast<std::uint8_t>(in[x * c + k] * gain);
            }
        }
    });
}

} // namespace

void perturb_camera(const std::string& kind, const Values& v, const cv::Mat& src, cv::Mat& dst,
                    std::uint64_t seed, bool rgb) {
    if (src.depth() != CV_8U) throw std::invalid_argument("camera perturbations need 8-bit images");
    if (kind == "brightness") {
        src.convertTo(dst, -1, 1.0, get(v, "delta")); // SLAMFuse's call: float arithmetic, saturated
    } else if (kind == "contrast") {
        // in float, as SLAMFuse computes it (for an integer C the same bytes as in double)
        const double c = get(v, "c");
        const auto f = static_cast<float>(259.0 * (c + 255.0) / (255.0 * (259.0 - c)));
        apply_lut(src, dst, [&](double i) { return f * (static_cast<float>(i) - 128.0f) + 128.0f; });
    } else if (kind == "gamma") {
        const double g = get(v, "gamma");
        apply_lut(src, dst, [&](double i) { return 255.0 * std::pow(i / 255.0, g); });
    } else if (kind == "blur") {
        const int k = static_cast<int>(get(v, "k"));
        cv::blur(src, dst, cv::Size(k, k));
    } else if (kind == "gaussian_blur") {
        const double sigma = get(v, "sigma");
        if (sigma <= 0) {
            src.copyTo(dst);
            return;
        }
        const int k = 2 * static_cast<int>(std::ceil(3 * sigma)) + 1;
        cv::GaussianBlur(src, dst, cv::Size(k, k), sigma, sigma);
    } else if (kind == "motion_blur") {
        cv::filter2D(src, dst, -1, motion_kernel(static_cast<int>(get(v, "length")), get(v, "angle_deg")));
    } else if (kind == "defocus") {
        const double r = get(v, "radius");
        if (r <= 0)
            src.copyTo(dst);
        else
            cv::filter2D(src, dst, -1, disc_kernel(r));
    } else if (kind == "noise") {
        add_noise(src, dst, get(v, "mean"), get(v, "stddev"), seed);
    } else if (kind == "slamfuse_noise") {
        randn_add(src, dst, get(v, "mean"), get(v, "stddev"), seed);
    } else if (kind == "salt_pepper") {
        salt_pepper(src, dst, get(v, "fraction"), get(v, "salt"), seed);
    } else if (kind == "jpeg") {
        jpeg_round_trip(src, dst, static_cast<int>(get(v, "quality")), rgb);
    } else if (kind == "occlusion") {
        occlude(src, dst, static_cast<int>(get(v, "count")), get(v, "size"), get(v, "value"), seed);
    } else if (kind == "vignetting") {
        vignette(src, dst, get(v, "strength"));
    } else if (kind == "overexposure") {
        src.convertTo(dst, -1, get(v, "gain"), 0);
    } else if (kind == "downscale") {
        const double f = get(v, "factor");
        cv::Mat small;
        const cv::Size size(std::max(1, static_cast<int>(std::lround(src.cols / f))),
                            std::max(1, static_cast<int>(std::lround(src.rows / f))));
        cv::resize(src, small, size, 0, 0, cv::INTER_AREA);
        cv::resize(small, dst, src.size(), 0, 0, cv::INTER_LINEAR);
    } else {
        throw std::invalid_argument("not a camera perturbation: " + kind);
    }
}

} // namespace slamfuse::fuzz
