// orb's place recognition (vocabulary.cpp, places.cpp): the tf-idf score by hand, and on real TUM fr3/teddy
// images, a query frame ranks first the keyframe taken three frames earlier (the same place) among 11
// keyframes spread over the whole 1.9 m path (0.14-0.24 m and 5-16 degrees apart by the ground truth).
// Measured: first for 10 of the 11 queries; frame 153 puts keyframe 150 second, 0.4328 against 0.4339
// for keyframe 135 (the camera turns 12.6 degrees between those two).
#include "support.hpp"

#include "algorithms/camera/orb/frame.hpp"
#include "algorithms/camera/orb/matching.hpp"
#include "algorithms/camera/orb/places.hpp"

#include <algorithm>
#include <doctest/doctest.h>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

using namespace slamfuse::algorithms::orb;

namespace {

/// The colour images of the teddy slice, in rgb.txt's order, as gray.
std::vector<std::string> teddy_images() {
    const std::string dir = slamfuse::test::data_dir("tum/rgbd_dataset_freiburg3_teddy") + "/";
    std::ifstream in(dir + "rgb.txt");
    std::vector<std::string> files;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string stamp, file;
        fields >> stamp >> file;
        files.push_back(dir + file);
    }
    return files;
}

cv::Mat descriptors_of(const Extractor& extractor, const std::string& file) {
    const cv::Mat gray = cv::imread(file, cv::IMREAD_GRAYSCALE);
    REQUIRE_FALSE(gray.empty());
    return extractor.extract(gray).descriptors;
}

} // namespace

TEST_CASE("bow_score is the sum of the smaller weights of the common words") {
    // a = {1: 0.5, 2: 0.3, 4: 0.2}, b = {2: 0.6, 3: 0.1, 4: 0.3}: min(0.3, 0.6) + min(0.2, 0.3) = 0.5,
    // which is 1 - |a - b|_1 / 2 = 1 - (0.5 + 0.3 + 0.1 + 0.1) / 2.
    const BowVector a{{1, 0.5}, {2, 0.3}, {4, 0.2}}, b{{2, 0.6}, {3, 0.1}, {4, 0.3}};
    CHECK(bow_score(a, b) == doctest::Approx(0.5));
    CHECK(bow_score(a, a) == doctest::Approx(1.0));
    CHECK(bow_score(a, {{3, 1.0}}) == 0);
}

TEST_CASE("a vocabulary's vector is L1-normalised and a word in every document weighs nothing") {
    // Two documents of two descriptors: all-zero bits in both, all-one bits only in the second.
    cv::Mat zeros = cv::Mat::zeros(2, 32, CV_8U), ones(2, 32, CV_8U, cv::Scalar(255));
    cv::Mat second;
    cv::vconcat(zeros.row(0), ones.row(0), second);
    const Vocabulary v = Vocabulary::train({zeros, second}, {2, 1, 10, 1000});
    REQUIRE(v.words() == 2);
    CHECK(v.word(zeros.ptr<std::uint8_t>(0)) != v.word(ones.ptr<std::uint8_t>(0)));
    // idf(zeros word) = ln(2/2) = 0, idf(ones word) = ln(2/1): the second document is the ones word alone.
    const BowVector bow = v.transform(second);
    REQUIRE(bow.size() == 1);
    CHECK(bow.begin()->first == v.word(ones.ptr<std::uint8_t>(0)));
    CHECK(bow.begin()->second == doctest::Approx(1.0));
    CHECK(v.transform(zeros).empty());
}

TEST_CASE("place recognition on teddy: a frame ranks the keyframe of its place first") {
    const std::vector<std::string> images = teddy_images();
    REQUIRE(images.size() == 160);
    OrbConfig config;
    const Extractor extractor(config);
    // Keyframes every 15 frames over the slice (frames 0, 15, ..., 150; the camera moves about 0.18 m
    // between two of them); the database trained on them alone.
    std::vector<cv::Mat> keyframes;
    for (std::size_t f = 0; f < images.size(); f += 15)
        keyframes.push_back(descriptors_of(extractor, images[f]));
    PlaceDatabase places;
    places.update(keyframes);
    REQUIRE(places.size() == static_cast<int>(keyframes.size()));
    CHECK(places.vocabulary().words() > 100);
    // Each query three frames after keyframe k (the same place, not an image the database holds): the
    // rank of keyframe k among the 11.
    int first = 0, queries = 0;
    for (std::size_t k = 0; k < keyframes.size(); ++k) {
        const std::size_t f = 15 * k + 3;
        if (f >= images.size()) break;
        const std::vector<Place> ranked = places.query(descriptors_of(extractor, images[f]), 11);
        REQUIRE(ranked.size() >= 2);
        const auto at = std::find_if(ranked.begin(), ranked.end(),
                                     [&](const Place& p) { return p.keyframe == static_cast<int>(k); });
        const long rank = at - ranked.begin();
        MESSAGE("frame " << f << ": keyframe " << k << " ranked " << rank + 1 << " (score " << ranked[0].score
                         << " first, " << ranked[1].score << " second)");
        ++queries;
        first += rank == 0;
        CHECK(rank <= 1); // never below second
    }
    CHECK(queries == 11);
    CHECK(first >= 10); // and first in all but one
}

TEST_CASE(
    "match_by_nodes compares only rows under the same node, skips unusable rows, keeps the ratio test") {
    // 32-byte descriptors that differ from zero in their first k bits: Hamming(a, b) = |k_a - k_b|.
    const auto rows = [](std::vector<int> bits) {
        cv::Mat m = cv::Mat::zeros(static_cast<int>(bits.size()), 32, CV_8U);
        for (int r = 0; r < m.rows; ++r)
            for (int b = 0; b < bits[static_cast<std::size_t>(r)]; ++b)
                m.at<std::uint8_t>(r, b / 8) |= static_cast<std::uint8_t>(1 << (b % 8));
        return m;
    };
    const cv::Mat query = rows({0, 40, 100});
    const cv::Mat train = rows({2, 41, 45, 0, 120});
    // Node 7: query 0, 1 against train 0, 1, 2; node 9: query 2 against train 4; train 3 (bits 0) is
    // under node 8, which no query row shares, so query 0 never sees it.
    const FeatureVector query_nodes{{7, {0, 1}}, {9, {2}}}, train_nodes{{7, {0, 1, 2}}, {8, {3}}, {9, {4}}};
    std::vector<char> usable(5, 1);
    // query 0: distances 2, 41, 45 to train 0, 1, 2: train 0 (2 <= 0.85 x 41). query 1: 38, 1, 5: train 1
    // (1 <= 0.85 x 5). query 2: train 4 alone in its node, at 20 (no second: the distance limit alone).
    auto m = match_by_nodes(query, query_nodes, train, train_nodes, usable, 60, 0.85);
    std::sort(m.begin(), m.end(), [](const Match& a, const Match& b) { return a.keypoint < b.keypoint; });
    REQUIRE(m.size() == 3);
    CHECK(m[0].point == 0);
    CHECK(m[0].keypoint == 0);
    CHECK(m[1].point == 1);
    CHECK(m[1].keypoint == 1);
    CHECK(m[2].point == 4);
    CHECK(m[2].keypoint == 2);
    // Train 1 unusable: query 1 sees 38 (train 0) and 5 (train 2): 5 <= 0.85 x 38, train 2. Query 0 keeps
    // train 0 (2 against 45).
    usable[1] = 0;
    m = match_by_nodes(query, query_nodes, train, train_nodes, usable, 60, 0.85);
    std::sort(m.begin(), m.end(), [](const Match& a, const Match& b) { return a.keypoint < b.keypoint; });
    REQUIRE(m.size() == 3);
    CHECK(m[1].point == 2);
    // A distance limit of 10 drops query 2's match (20).
    CHECK(match_by_nodes(query, query_nodes, train, train_nodes, usable, 10, 0.85).size() == 2);
}

TEST_CASE("consistent_rotation keeps the matches of the three fullest 12-degree bins of angle change") {
    // Train keypoints at 0 degrees; query angles give the change train - query (mod 360):
    //   5 matches turned by 10 (bin 0), 3 by 100 (bin 8), 2 by 200 (bin 16), 1 by 300 (bin 25).
    std::vector<cv::KeyPoint> train, query;
    std::vector<Match> matches;
    for (const float turn : {10.f, 10.f, 10.f, 10.f, 10.f, 100.f, 100.f, 100.f, 200.f, 200.f, 300.f}) {
        const int i = static_cast<int>(train.size());
        train.emplace_back(cv::Point2f(0, 0), 31.f, 0.f);
        query.emplace_back(cv::Point2f(0, 0), 31.f, 360.f - turn);
        matches.push_back({i, i});
    }
    const std::vector<Match> kept = consistent_rotation(matches, train, query);
    REQUIRE(kept.size() == 10); // all but the one turned by 300
    for (const Match& m : kept)
        CHECK(m.point != 10);
    // A bin under a tenth of the fullest is dropped even among the three: 30 matches at 10 degrees, 2 at 100.
    std::vector<Match> many;
    std::vector<cv::KeyPoint> t2, q2;
    for (int i = 0; i < 32; ++i) {
        t2.emplace_back(cv::Point2f(0, 0), 31.f, 0.f);
        q2.emplace_back(cv::Point2f(0, 0), 31.f, i < 30 ? 350.f : 260.f);
        many.push_back({i, i});
    }
    CHECK(consistent_rotation(many, t2, q2).size() == 30);
}
