// Trains an ORB vocabulary for ORB-SLAM2 with its bundled DBoW2, for where the original ORBvoc.txt is not
// at hand: the descriptors are extracted exactly as ORB-SLAM2's tracker extracts them (its ORBextractor
// with upstream's settings: 1000 features, scale 1.2, 8 levels, FAST 20 / 7), then
// TemplatedVocabulary::create clusters them hierarchically (k-means++ with k branches, L levels; TF-IDF
// weights, L1 score, the defaults of ORB-SLAM2's ORBvoc.txt), and saveToTextFile writes the text format
// that System loads. DBoW2's seeding is fixed (seed 0), so the same images give the same vocabulary.
// Usage: train-vocabulary OUT.txt K L IMAGE...
#include "ORBextractor.h"
#include "ORBVocabulary.h"
#include "Thirdparty/DBoW2/DUtils/Random.h"

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 5) {
        std::cerr << "usage: train-vocabulary OUT.txt K L IMAGE...\n";
        return 2;
    }
    const std::string out = argv[1];
    const int k = std::atoi(argv[2]), levels = std::atoi(argv[3]);
    if (k < 2 || levels < 1) {
        std::cerr << "train-vocabulary: error: K must be at least 2 and L at least 1\n";
        return 2;
    }
    const auto start = std::chrono::steady_clock::now();
    ORB_SLAM2::ORBextractor extractor(1000, 1.2f, 8, 20, 7);
    std::vector<std::vector<cv::Mat>> features;
    std::size_t descriptors = 0;
    for (int i = 4; i < argc; ++i) {
        const cv::Mat image = cv::imread(argv[i], cv::IMREAD_GRAYSCALE);
        if (image.empty()) {
            std::cerr << "train-vocabulary: error: cannot read the image " << argv[i] << "\n";
            return 1;
        }
        std::vector<cv::KeyPoint> keypoints;
        cv::Mat rows;
        extractor(image, cv::Mat(), keypoints, rows);
        std::vector<cv::Mat> image_features;
        for (int r = 0; r < rows.rows; ++r)
            image_features.push_back(rows.row(r).clone());
        descriptors += image_features.size();
        features.push_back(std::move(image_features));
    }
    DUtils::Random::SeedRandOnce(0);
    ORB_SLAM2::ORBVocabulary vocabulary(k, levels, DBoW2::TF_IDF, DBoW2::L1_NORM);
    vocabulary.create(features);
    vocabulary.saveToTextFile(out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "train-vocabulary: " << features.size() << " images, " << descriptors << " descriptors, k "
              << k << ", L " << levels << ": " << vocabulary.size() << " words in " << seconds << " s -> "
              << out << "\n";
    return 0;
}
