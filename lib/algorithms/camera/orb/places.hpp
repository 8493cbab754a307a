#pragma once
// Place recognition over keyframes (ORB-SLAM's keyframe database, on a vocabulary of our own): each
// keyframe's tf-idf word vector and an inverted index word -> keyframes holding it; a query scores only
// the keyframes that share a word with it (vocabulary.hpp: the weights and the score).
//
// The vocabulary is trained on the keyframes themselves, when the database is first asked and again
// each time the keyframes have doubled since (so that its words follow the scene; the cost of training
// stays a bounded sample, amortised over the keyframes); keyframes added in between are indexed with
// the vocabulary as it is.
#include "algorithms/camera/orb/vocabulary.hpp"

#include <utility>
#include <vector>

namespace slamfuse::algorithms::orb {

struct Place {
    int keyframe;
    double score;
};

class PlaceDatabase {
  public:
    explicit PlaceDatabase(const VocabularySettings& settings = {}) : settings_(settings) {}
    /// Brings the index up to `keyframes` (descriptors of keyframe 0, 1, ...; those already indexed are
    /// not read again unless the vocabulary is trained anew).
    void update(const std::vector<cv::Mat>& keyframes);
    /// The `n` keyframes of highest score against `descriptors`, best first; only those sharing a word.
    /// `features`, when given, gets the descriptors' direct index (for match_by_nodes).
    std::vector<Place> query(const cv::Mat& descriptors, int n, FeatureVector* features = nullptr) const;
    int size() const { return static_cast<int>(vectors_.size()); }
    const Vocabulary& vocabulary() const { return vocabulary_; }
    /// A keyframe's direct index (its descriptor rows by vocabulary node).
    const FeatureVector& features(int keyframe) const {
        return features_[static_cast<std::size_t>(keyframe)];
    }

  private:
    void index(const cv::Mat& descriptors);
    VocabularySettings settings_;
    Vocabulary vocabulary_;
    int trained_on_ = 0;
    std::vector<BowVector> vectors_;
    std::vector<FeatureVector> features_;
    std::vector<std::vector<std::pair<int, double>>> inverted_; // word -> (keyframe, weight)
};

} // namespace slamfuse::algorithms::orb
