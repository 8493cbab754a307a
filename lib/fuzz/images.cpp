// The module slamfuse-image-perturbations.so: image and depth perturbations through OpenCV (images.hpp).
#include "fuzz/images.hpp"

#include "fuzz/camera.hpp"
#include "fuzz/depth.hpp"
#include "modules/modules.hpp"
#include "stream/opencv.hpp"

#include <opencv2/core/utility.hpp>

namespace slamfuse::fuzz {

struct ImageBuffers {
    cv::Mat images[2]; // camera results, ping-pong along a chain of perturbations
    cv::Mat metres, raw;
};

namespace {

ImageBuffers* make_buffers() {
    return new ImageBuffers;
}

void free_buffers(ImageBuffers* buffers) {
    delete buffers;
}

stream::Image camera(ImageBuffers& buffers, const stream::Image& image, const std::vector<ImageStep>& steps,
                     bool rgb) {
    cv::Mat current = stream::as_mat(image);
    int next = 0;
    for (const ImageStep& step : steps) {
        cv::Mat& out = buffers.images[next];
        next ^= 1;
        perturb_camera(*step.kind, *step.values, current, out, step.seed, rgb);
        current = out;
    }
    return stream::as_image(current, image.format, image.depth_scale);
}

stream::Image depth(ImageBuffers& buffers, const stream::Image& image, double scale,
                    const std::vector<ImageStep>& steps) {
    const cv::Mat raw_in = stream::as_mat(image);
    cv::Mat& metres = buffers.metres;
    metres.create(raw_in.size(), CV_32F);
    // raw / scale divided in double and rounded once to float, so that a raw value at a round number of
    // metres (TUM: 4000 = 0.8 m) becomes the same float as that number in the config.
    if (image.format == stream::PixelFormat::Depth32F)
        raw_in.copyTo(metres);
    else
        for (int y = 0; y < raw_in.rows; ++y)
            for (int x = 0; x < raw_in.cols; ++x)
                metres.at<float>(y, x) = static_cast<float>(raw_in.at<std::uint16_t>(y, x) / scale);
    for (const ImageStep& step : steps)
        perturb_depth(*step.kind, *step.values, metres, step.seed);
    metres.convertTo(buffers.raw, stream::cv_type(image.format), scale);
    return stream::as_image(buffers.raw, image.format, image.depth_scale);
}

void set_threads(int threads) {
    cv::setNumThreads(threads);
}

const ImagePerturbationModule kModule{make_buffers, free_buffers, camera, depth, set_threads};

} // namespace

} // namespace slamfuse::fuzz

SLAMFUSE_MODULE(slamfuse::fuzz::kModule)
