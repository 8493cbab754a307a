#include "algorithms/camera/orb/vocabulary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core/hal/hal.hpp>
#include <random>
#include <set>

namespace slamfuse::algorithms::orb {

namespace {

using Descriptor = const std::uint8_t*;
constexpr int kBytes = 32;

int hamming(Descriptor a, Descriptor b) {
    return cv::hal::normHamming(a, b, kBytes);
}

/// k-means++ seeds: the first at random, each next drawn with probability proportional to the squared
/// distance to its nearest seed so far.
std::vector<std::array<std::uint8_t, kBytes>> seeds(const std::vector<Descriptor>& members, int k,
                                                    std::mt19937& rng) {
    std::vector<std::array<std::uint8_t, kBytes>> centres;
    const auto add = [&](Descriptor d) {
        centres.emplace_back();
        std::copy(d, d + kBytes, centres.back().begin());
    };
    add(members[rng() % members.size()]);
    std::vector<double> d2(members.size(), std::numeric_limits<double>::max());
    while (static_cast<int>(centres.size()) < k) {
        double total = 0;
        for (std::size_t i = 0; i < members.size(); ++i) {
            const double d = hamming(members[i], centres.back().data());
            d2[i] = std::min(d2[i], d * d);
            total += d2[i];
        }
        if (total <= 0) break; // fewer distinct descriptors than k
        double pick = total * (static_cast<double>(rng()) / (static_cast<double>(std::mt19937::max()) + 1));
        std::size_t i = 0;
        while (i + 1 < members.size() && (pick -= d2[i]) >= 0)
            ++i;
        add(members[i]);
    }
    return centres;
}

int nearest(Descriptor d, const std::vector<std::array<std::uint8_t, kBytes>>& centres) {
    int best = std::numeric_limits<int>::max(), best_c = 0;
    for (std::size_t c = 0; c < centres.size(); ++c)
        if (const int h = hamming(d, centres[c].data()); h < best) best = h, best_c = static_cast<int>(c);
    return best_c;
}

/// Each cluster's bitwise majority (a tie gives 0); an empty cluster keeps its centre.
void majorities(const std::vector<Descriptor>& members, const std::vector<int>& cluster,
                std::vector<std::array<std::uint8_t, kBytes>>& centres) {
    std::vector<std::array<int, kBytes * 8>> ones(centres.size(), std::array<int, kBytes * 8>{});
    std::vector<int> size(centres.size(), 0);
    for (std::size_t i = 0; i < members.size(); ++i) {
        auto& count = ones[static_cast<std::size_t>(cluster[i])];
        ++size[static_cast<std::size_t>(cluster[i])];
        for (int b = 0; b < kBytes * 8; ++b)
            count[static_cast<std::size_t>(b)] += (members[i][b / 8] >> (b % 8)) & 1;
    }
    for (std::size_t c = 0; c < centres.size(); ++c) {
        if (size[c] == 0) continue;
        centres[c].fill(0);
        for (int b = 0; b < kBytes * 8; ++b)
            if (2 * ones[c][static_cast<std::size_t>(b)] > size[c])
                centres[c][static_cast<std::size_t>(b / 8)] |= static_cast<std::uint8_t>(1 << (b % 8));
    }
}

} // namespace

Vocabulary Vocabulary::train(const std::vector<cv::Mat>& documents, const VocabularySettings& settings) {
    Vocabulary v;
    v.direct_level_ = settings.direct_level;
    std::size_t total = 0;
    for (const cv::Mat& d : documents)
        total += static_cast<std::size_t>(d.rows);
    if (total == 0) return v;
    const std::size_t step =
        std::max<std::size_t>(1, total / static_cast<std::size_t>(settings.max_descriptors));
    std::vector<Descriptor> sample;
    std::size_t i = 0;
    for (const cv::Mat& d : documents)
        for (int r = 0; r < d.rows; ++r, ++i)
            if (i % step == 0) sample.push_back(d.ptr<std::uint8_t>(r));
    v.nodes_.emplace_back();
    v.split(0, std::move(sample), 0, settings);
    // idf over the documents: ln(N / documents holding the word).
    std::vector<int> holding(v.idf_.size(), 0);
    for (const cv::Mat& d : documents) {
        std::set<int> seen;
        for (int r = 0; r < d.rows; ++r)
            seen.insert(v.word(d.ptr<std::uint8_t>(r)));
        for (int w : seen)
            ++holding[static_cast<std::size_t>(w)];
    }
    const double n = static_cast<double>(documents.size());
    for (std::size_t w = 0; w < v.idf_.size(); ++w)
        v.idf_[w] = std::log(n / std::max(1, holding[w]));
    return v;
}

void Vocabulary::split(int node, std::vector<const std::uint8_t*> members, int level,
                       const VocabularySettings& s) {
    if (level == s.depth || static_cast<int>(members.size()) <= s.branching) {
        nodes_[static_cast<std::size_t>(node)].word = static_cast<int>(idf_.size());
        idf_.push_back(0);
        return;
    }
    std::mt19937 rng(static_cast<std::uint32_t>(node));
    auto centres = seeds(members, s.branching, rng);
    std::vector<int> cluster(members.size(), -1);
    for (int round = 0; round < s.iterations; ++round) {
        bool changed = false;
        for (std::size_t i = 0; i < members.size(); ++i)
            if (const int c = nearest(members[i], centres); c != cluster[i]) cluster[i] = c, changed = true;
        if (!changed) break;
        majorities(members, cluster, centres);
    }
    std::vector<std::vector<Descriptor>> groups(centres.size());
    for (std::size_t i = 0; i < members.size(); ++i)
        groups[static_cast<std::size_t>(cluster[i])].push_back(members[i]);
    members.clear();
    const int first = static_cast<int>(nodes_.size());
    int children = 0;
    for (std::size_t c = 0; c < centres.size(); ++c)
        if (!groups[c].empty()) {
            nodes_.emplace_back();
            nodes_.back().centre = centres[c];
            ++children;
        }
    nodes_[static_cast<std::size_t>(node)].first_child = first;
    nodes_[static_cast<std::size_t>(node)].children = children;
    int child = first;
    for (auto& g : groups)
        if (!g.empty()) split(child++, std::move(g), level + 1, s);
}

int Vocabulary::descend(const std::uint8_t* descriptor, int* at_level) const {
    int node = 0, level = 0;
    while (nodes_[static_cast<std::size_t>(node)].word < 0) {
        if (level++ == direct_level_ && at_level) *at_level = node;
        const Node& n = nodes_[static_cast<std::size_t>(node)];
        int best = std::numeric_limits<int>::max();
        for (int c = n.first_child; c < n.first_child + n.children; ++c)
            if (const int h = hamming(descriptor, nodes_[static_cast<std::size_t>(c)].centre.data());
                h < best)
                best = h, node = c;
    }
    if (level <= direct_level_ && at_level) *at_level = node; // a leaf at or above the level
    return nodes_[static_cast<std::size_t>(node)].word;
}

int Vocabulary::word(const std::uint8_t* descriptor) const {
    return descend(descriptor, nullptr);
}

BowVector Vocabulary::transform(const cv::Mat& descriptors, FeatureVector* features) const {
    BowVector v;
    if (features) features->clear();
    if (empty() || descriptors.rows == 0) return v;
    for (int r = 0; r < descriptors.rows; ++r) {
        int node = 0;
        v[descend(descriptors.ptr<std::uint8_t>(r), &node)] += 1;
        if (features) (*features)[node].push_back(r);
    }
    double sum = 0;
    for (auto it = v.begin(); it != v.end();) {
        it->second *= idf_[static_cast<std::size_t>(it->first)] / descriptors.rows;
        if (it->second > 0)
            sum += it->second, ++it;
        else
            it = v.erase(it); // a word every training document holds tells no place apart
    }
    for (auto& [w, x] : v)
        x /= sum;
    return v;
}

double bow_score(const BowVector& a, const BowVector& b) {
    double s = 0;
    auto i = a.begin();
    auto j = b.begin();
    while (i != a.end() && j != b.end()) {
        if (i->first < j->first)
            ++i;
        else if (j->first < i->first)
            ++j;
        else
            s += std::min(i->second, j->second), ++i, ++j;
    }
    return s;
}

} // namespace slamfuse::algorithms::orb
