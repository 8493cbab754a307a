// slam-eval-bench: in-process timings of file-mode evaluation against the time to just parse the two
// files (the baseline, measured in the same run). Used by scripts/bench-eval.sh; prints JSON.
#include "eval/trajectory_eval.hpp"
#include "geometry/trajectory_io.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace slamfuse;

namespace {

/// Milliseconds over the repeats: the median and the spread (25th and 75th percentiles, nearest rank).
struct Timing {
    double median = 0, p25 = 0, p75 = 0;
};

Timing quartiles(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return v[static_cast<std::size_t>(q * (v.size() - 1) + 0.5)]; };
    return {at(0.5), at(0.25), at(0.75)};
}

template <class F> Timing time_ms(int repeats, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        const auto start = std::chrono::steady_clock::now();
        f();
        t.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    return quartiles(t);
}

/// "NAME_ms": median, "NAME_p25_ms", "NAME_p75_ms".
std::string json_timing(const char* name, const Timing& t) {
    char text[160];
    std::snprintf(text, sizeof text, "\"%s_ms\": %.3f, \"%s_p25_ms\": %.3f, \"%s_p75_ms\": %.3f", name,
                  t.median, name, t.p25, name, t.p75);
    return text;
}

void run_case(const char* name, const std::string& gt_path, const std::string& est_path,
              const eval::TrajectoryConfig& config, int repeats, bool last) {
    geometry::Trajectory gt, est;
    const Timing parse = time_ms(repeats, [&] {
        gt = geometry::read_trajectory(gt_path);
        est = geometry::read_trajectory(est_path);
    });
    double rmse = 0;
    std::size_t rpe_pairs = 0;
    const Timing metrics = time_ms(repeats, [&] {
        const eval::TrajectoryResult r = eval::evaluate_trajectory(gt, est, config);
        rmse = r.ape_trans.rmse;
        rpe_pairs = r.rpe_pairs.size();
    });
    const Timing total = time_ms(repeats, [&] {
        const geometry::Trajectory g = geometry::read_trajectory(gt_path);
        const geometry::Trajectory e = geometry::read_trajectory(est_path);
        rmse = eval::evaluate_trajectory(g, e, config).ape_trans.rmse;
    });
    std::printf("  {\"case\": \"%s\", \"gt_poses\": %zu, \"est_poses\": %zu, \"rpe_pairs\": %zu, "
                "\"ape_rmse\": %.9g,\n   %s,\n   %s,\n   %s, \"total_over_parse\": %.3f}%s\n",
                name, gt.size(), est.size(), rpe_pairs, rmse, json_timing("parse", parse).c_str(),
                json_timing("metrics", metrics).c_str(), json_timing("total", total).c_str(),
                total.median / parse.median, last ? "" : ",");
}

} // namespace

int main(int argc, char** argv) {
    const char* env = std::getenv("SLAM_DATA");
    const std::string data = argc > 1 ? argv[1] : env ? env : "../shared/data";
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 21;
    try {
        eval::TrajectoryConfig tum;
        tum.rpe = {1.0, eval::DeltaUnit::Metres, true};
        eval::TrajectoryConfig kitti;
        kitti.kitti = true;
        std::printf("[\n");
        run_case("fr2_desk_ORB, APE + RPE 1 m all pairs",
                 data + "/tum/rgbd_dataset_freiburg2_desk/groundtruth.txt",
                 data + "/estimates/fr2_desk_ORB.txt", tum, repeats, false);
        run_case("KITTI 00 ORB, APE + RPE + --kitti", data + "/kitti/odometry/dataset/poses/00.txt",
                 data + "/estimates/KITTI_00_ORB.txt", kitti, repeats, true);
        std::printf("]\n");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slam-eval-bench: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
