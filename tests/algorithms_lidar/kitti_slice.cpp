#include "kitti_slice.hpp"

#include "rewrite.hpp"
#include "run_output.hpp"
#include "support.hpp"

#include "stream/writer.hpp"

#include <doctest/doctest.h>

#include <cctype>
#include <limits>

namespace slamfuse::test {

const std::string& kitti_stream() {
    static const std::string path = [] {
        const std::string p = temp_dir() + "/kitti_lidar.slam";
        const std::string slice = data_dir("kitti/raw/2011_09_26/2011_09_26_drive_0013_sync");
        const Run r = sh(bin("slam-convert") + " kitti --no-images '" + slice + "' > '" + p + "'");
        REQUIRE_MESSAGE(r.exit_code == 0, r.err);
        return p;
    }();
    return path;
}

std::string run_algorithm(const std::string& stream, const std::string& algorithm) {
    std::string name = algorithm; // "loam --param rings=elevation" -> "loam__param_rings_elevation"
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    const std::string out = stream + "." + name + ".slam";
    const Run r = sh(bin("slam-run") + " " + algorithm + " < '" + stream + "' > '" + out + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return out;
}

nlohmann::json evaluate(const std::string& run_output, const std::string& align) {
    const Run r = sh(bin("slam-eval") + " --json --associate nearest --max-dt 0.03 --align " + align +
                     " < '" + run_output + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return nlohmann::json::parse(r.out);
}

void rewrite(const std::string& in, const std::string& out,
             const std::function<bool(std::uint64_t, std::vector<stream::Point>&)>& edit) {
    rewrite_stream(in, out, [&](const stream::Record& r, stream::Writer& writer) {
        if (r.type() != stream::RecordType::PointCloud) return false;
        const auto cloud = stream::decode<stream::PointCloud>(r);
        std::vector<stream::Point> points(cloud.points.begin(), cloud.points.end());
        if (edit(r.header.frame_id, points)) writer.write(r.meta(), stream::PointCloud{points});
        return true;
    });
}

void check_kitti_targets(const std::string& algorithm) {
    const std::string out = run_algorithm(kitti_stream(), algorithm);
    const nlohmann::json aligned = evaluate(out, "se3");
    const nlohmann::json raw = evaluate(out, "none");
    MESSAGE(algorithm << " ATE se3 " << ate(aligned) << " m, unaligned " << ate(raw) << " m");
    CHECK(aligned["pairs"].get<int>() == 40);
    CHECK(ate(aligned) <= 0.10);
    CHECK(ate(raw) <= 0.60);
    CHECK_FALSE(aligned["failure"]["failed"].get<bool>());
}

void check_damaged_slice(const std::string& algorithm) {
    const std::string damaged = temp_dir() + "/damaged.slam";
    const float nan = std::numeric_limits<float>::quiet_NaN();
    rewrite(kitti_stream(), damaged, [&](std::uint64_t frame, std::vector<stream::Point>& points) {
        if (frame == 10) points.clear(); // empty scan
        if (frame == 11)                 // all beyond max_range
            for (auto& p : points)
                p.x *= 1000, p.y *= 1000, p.z *= 1000;
        if (frame == 12) // NaN points among good ones
            for (std::size_t i = 0; i < points.size(); i += 3)
                points[i].x = nan;
        if (frame == 20) // a sudden 40 m jump
            for (auto& p : points)
                p.x += 40;
        return true;
    });
    const std::string out = run_algorithm(damaged, algorithm);

    const RunOutput run = read_run_output(out);
    CHECK(run.complete);
    auto events = run.events;
    for (std::uint64_t lost : {10u, 11u, 20u}) {
        CAPTURE(lost);
        CHECK_FALSE(run.poses.count(lost));
        REQUIRE(events.count(lost));
        CHECK(events[lost].front() == stream::EventKind::TrackingLost);
    }
    CHECK(run.poses.count(12)); // NaN points are dropped; the rest tracks
    CHECK(run.poses.size() == 37);
    for (std::uint64_t back : {12u, 21u}) { // the first good scan after lost ones
        CAPTURE(back);
        REQUIRE(events.count(back));
        CHECK(events[back].front() == stream::EventKind::Relocalised);
    }

    // Carrying on means carrying on well: the 37 tracked frames still meet the accuracy target.
    const nlohmann::json j = evaluate(out, "se3");
    MESSAGE(algorithm << " ATE se3 on the damaged slice " << ate(j) << " m");
    CHECK(ate(j) <= 0.10);
}

} // namespace slamfuse::test
