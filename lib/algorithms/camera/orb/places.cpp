#include "algorithms/camera/orb/places.hpp"

#include <algorithm>

namespace slamfuse::algorithms::orb {

void PlaceDatabase::update(const std::vector<cv::Mat>& keyframes) {
    const int n = static_cast<int>(keyframes.size());
    if (n == 0) return;
    if (vocabulary_.empty() || n >= 2 * trained_on_) {
        vocabulary_ = Vocabulary::train(keyframes, settings_);
        trained_on_ = n;
        vectors_.clear();
        features_.clear();
        inverted_.assign(static_cast<std::size_t>(vocabulary_.words()), {});
    }
    for (int k = size(); k < n; ++k)
        index(keyframes[static_cast<std::size_t>(k)]);
}

void PlaceDatabase::index(const cv::Mat& descriptors) {
    const int k = size();
    features_.emplace_back();
    vectors_.push_back(vocabulary_.transform(descriptors, &features_.back()));
    for (const auto& [word, weight] : vectors_.back())
        inverted_[static_cast<std::size_t>(word)].emplace_back(k, weight);
}

std::vector<Place> PlaceDatabase::query(const cv::Mat& descriptors, int n, FeatureVector* features) const {
    // The score sum_w min(q_w, d_w), accumulated word by word over the keyframes that hold each word.
    std::vector<double> score(vectors_.size(), 0.0);
    for (const auto& [word, weight] : vocabulary_.transform(descriptors, features))
        for (const auto& [k, w] : inverted_[static_cast<std::size_t>(word)])
            score[static_cast<std::size_t>(k)] += std::min(weight, w);
    std::vector<Place> places;
    for (std::size_t k = 0; k < score.size(); ++k)
        if (score[k] > 0) places.push_back({static_cast<int>(k), score[k]});
    std::sort(places.begin(), places.end(), [](const Place& a, const Place& b) {
        return a.score > b.score || (a.score == b.score && a.keyframe > b.keyframe);
    });
    if (static_cast<int>(places.size()) > n) places.resize(static_cast<std::size_t>(std::max(0, n)));
    return places;
}

} // namespace slamfuse::algorithms::orb
