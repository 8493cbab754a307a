// Baseline of `make bench-fuzz`: cv::blur (k x k) on every image of a stream, in a loop, reading the
// stream the way slam-fuzz does (mapped). Prints the seconds the loop took.
#include "stream/opencv.hpp"
#include "stream/reader.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

int main(int argc, char** argv) {
    const int k = argc > 1 ? std::atoi(argv[1]) : 5;
    cv::setNumThreads(1);
    const auto start = std::chrono::steady_clock::now();
    slamfuse::stream::Reader reader(0);
    double checksum = 0;
    cv::Mat out;
    while (const auto* r = reader.next()) {
        if (r->type() != slamfuse::stream::RecordType::Image) continue;
        const auto image = slamfuse::stream::decode<slamfuse::stream::Image>(*r);
        cv::blur(slamfuse::stream::as_mat(image), out, cv::Size(k, k));
        checksum += out.at<std::uint8_t>(0, 0);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%.6f %g\n", s, checksum);
    return 0;
}
