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
#include <array>
#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <vector>

namespace slamfuse::algorithms::orb {

using BowVector = std::map<int, double>; // word -> weight

struct VocabularySettings {
    int branching = 8;
    int depth = 3;
    int iterations = 10;        // k-majority rounds a node at most
    int max_descriptors = 8000; // training sample, taken evenly over the documents
};

class Vocabulary {
  public:
    /// Trains on `documents` (CV_8U, one 32-byte descriptor a row). Deterministic (fixed seed).
    static Vocabulary train(const std::vector<cv::Mat>& documents, const VocabularySettings& settings = {});
    bool empty() const { return nodes_.empty(); }
    int words() const { return static_cast<int>(idf_.size()); }
    int word(const std::uint8_t* descriptor) const;
    BowVector transform(const cv::Mat& descriptors) const;

  private:
    struct Node {
        std::array<std::uint8_t, 32> centre{};
        int first_child = -1, children = 0;
        int word = -1; // leaves only
    };
    void split(int node, std::vector<const std::uint8_t*> members, int level, const VocabularySettings& s);
    std::vector<Node> nodes_;
    std::vector<double> idf_;
};

double bow_score(const BowVector& a, const BowVector& b);

} // namespace slamfuse::algorithms::orb
