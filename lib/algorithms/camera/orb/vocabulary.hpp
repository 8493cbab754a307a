#pragma once
// A binary vocabulary of ORB descriptors, trained on the keyframes seen so far (there is no DBoW2
// vocabulary to ship): a tree of `branching` clusters a node, `depth` levels deep. Each node's members
// are clustered by k-majority (k-means under the Hamming distance, a centre being the bitwise majority
// of its members; Grana et al. 2013), seeded by k-means++; the leaves are the words. A descriptor's word:
// the nearest centre at each level, from the root down.
//
// Weights (tf-idf, as DBoW2): idf_w = ln(N / n_w) over the N training documents (keyframes), n_w of which
// hold word w; a document's vector v_w = (count_w / descriptors) idf_w, L1-normalised. Score of two
// vectors: s(a, b) = 1 - |a - b|_1 / 2 = sum over common words of min(a_w, b_w), in [0, 1].
//
// The direct index (DBoW2's FeatureVector): a document's descriptor rows grouped by the node their descent
// passes at `direct_level` (the leaf, when the descent ends above it); matching two documents compares
// only the rows under the same node (ORB-SLAM's SearchByBoW).
#include <array>
#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <vector>

namespace slamfuse::algorithms::orb {

using BowVector = std::map<int, double>;               // word -> weight
using FeatureVector = std::map<int, std::vector<int>>; // node -> descriptor rows under it

struct VocabularySettings {
    int branching = 8;
    int depth = 3;
    int iterations = 10;        // k-majority rounds a node at most
    int max_descriptors = 8000; // training sample, taken evenly over the documents
    int direct_level = 2;       // the direct index's nodes: 2 levels under the root (up to 64)
};

class Vocabulary {
  public:
    /// Trains on `documents` (CV_8U, one 32-byte descriptor a row). Deterministic (fixed seed).
    static Vocabulary train(const std::vector<cv::Mat>& documents, const VocabularySettings& settings = {});
    bool empty() const { return nodes_.empty(); }
    int words() const { return static_cast<int>(idf_.size()); }
    int word(const std::uint8_t* descriptor) const;
    /// The document's word vector and, when `features` is given, its direct index.
    BowVector transform(const cv::Mat& descriptors, FeatureVector* features = nullptr) const;

  private:
    struct Node {
        std::array<std::uint8_t, 32> centre{};
        int first_child = -1, children = 0;
        int word = -1; // leaves only
    };
    void split(int node, std::vector<const std::uint8_t*> members, int level, const VocabularySettings& s);
    /// The word of `descriptor`, and in `node` the node its descent passes at the direct index's level.
    int descend(const std::uint8_t* descriptor, int* node) const;
    std::vector<Node> nodes_;
    int direct_level_ = 2;
    std::vector<double> idf_;
};

double bow_score(const BowVector& a, const BowVector& b);

} // namespace slamfuse::algorithms::orb
