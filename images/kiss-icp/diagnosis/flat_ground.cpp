// Why upstream KISS-ICP stands still on slamfuse's synthetic scenes (images/kiss-icp/README.md, "Flat
// ground"): upstream's own parts (PRBonn/kiss-icp 4bd9a10) on a slamfuse stream, one thing varied at a time.
// KissICP::RegisterFrame's body is replayed from its parts (Preprocessor, VoxelDownsample, AdaptiveThreshold,
// Registration, VoxelHashMap) so that the kernel scale, the threshold, the initial guess and the points can
// be varied; with nothing varied it gives KissICP's poses bit for bit (`library` runs KissICP itself to show
// it). Built and run inside slamfuse/kiss-icp by run.sh. Prints, per run, the RMS of |t_est - t_true| with
// both in the first scan's LiDAR frame, the truth taken at the next stamp (the sweep's end, where upstream's
// pose is when it deskews) or at the stamp (no deskew); and with pair=K a single registration of scan K
// against scan K-1 placed at its true pose (both deskewed with the true motion), started from several
// guesses.
#include "stream/eigen_pose.hpp"
#include "stream/reader.hpp"

#include <kiss_icp/core/Preprocessing.hpp>
#include <kiss_icp/core/Registration.hpp>
#include <kiss_icp/core/Threshold.hpp>
#include <kiss_icp/core/VoxelHashMap.hpp>
#include <kiss_icp/core/VoxelUtils.hpp>
#include <kiss_icp/pipeline/KissICP.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

using namespace slamfuse;
using Points = std::vector<Eigen::Vector3d>;

struct Options {
    double max_range = 100, voxel = 0; // 0: max_range / 100
    double kernel_factor = 1;          // the Geman-McClure scale is kernel_factor * sigma (upstream: 1)
    double fixed_sigma = 0;            // > 0: instead of the adaptive threshold
    double ground_cut = -1e9;          // points below this z (sensor frame, m) are dropped
    bool deskew = true, times = true, oracle_guess = false, library = false;
    int pair = 0;
};

struct Scan {
    std::uint64_t frame;
    Points points;
    std::vector<double> times;
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i], key = a.substr(0, a.find('=')), value = a.substr(a.find('=') + 1);
        if (key == "max_range")
            o.max_range = std::stod(value);
        else if (key == "voxel")
            o.voxel = std::stod(value);
        else if (key == "kernel")
            o.kernel_factor = std::stod(value);
        else if (key == "sigma")
            o.fixed_sigma = std::stod(value);
        else if (key == "ground_cut")
            o.ground_cut = std::stod(value);
        else if (key == "pair")
            o.pair = std::stoi(value);
        else if (a == "nodeskew")
            o.deskew = false;
        else if (a == "notimes")
            o.times = false;
        else if (a == "oracle")
            o.oracle_guess = true;
        else if (a == "library")
            o.library = true;
        else
            throw std::invalid_argument("unknown option " + a);
    }
    if (o.voxel <= 0) o.voxel = o.max_range / 100;
    return o;
}

int main(int argc, char** argv) try {
    if (argc < 2) throw std::invalid_argument("usage: flat_ground STREAM [options]");
    const Options o = parse(argc, argv);
    stream::Reader reader(::open(argv[1], O_RDONLY));
    std::map<std::uint64_t, Eigen::Isometry3d> body; // true T_world_body at each stamp
    std::vector<Scan> scans;
    Eigen::Isometry3d T_bl = Eigen::Isometry3d::Identity();
    while (const stream::Record* r = reader.next()) {
        if (r->type() == stream::RecordType::GroundTruthPose)
            body[r->header.frame_id] = stream::to_isometry(stream::decode<stream::PoseRecord>(*r).pose);
        if (r->type() != stream::RecordType::PointCloud) continue;
        T_bl = stream::to_isometry(reader.sensor(r->header.sensor_id).T_body_sensor);
        Scan scan{r->header.frame_id, {}, {}};
        for (const stream::Point& p : stream::decode<stream::PointCloud>(*r).points) {
            if (p.z < o.ground_cut) continue;
            scan.points.emplace_back(p.x, p.y, p.z);
            if (o.times) scan.times.push_back(p.time);
        }
        scans.push_back(std::move(scan));
    }
    const Eigen::Isometry3d L0_inv = (body.at(scans.at(0).frame) * T_bl).inverse();
    const auto lidar = [&](std::uint64_t f) { return Eigen::Isometry3d(L0_inv * body.at(f) * T_bl); };
    const auto se3 = [](const Eigen::Isometry3d& T) { return Sophus::SE3d(T.matrix()); };
    const auto is_ground = [](const Eigen::Vector3d& p) { return p.z() < -1.3; }; // the sensor 1.5 m up

    kiss_icp::pipeline::KISSConfig c;
    c.max_range = o.max_range, c.voxel_size = o.voxel, c.deskew = o.deskew, c.max_num_threads = 1;
    kiss_icp::pipeline::KissICP pipeline(c);
    const kiss_icp::Preprocessor preprocessor(c.max_range, c.min_range, c.deskew, 1);
    kiss_icp::Registration registration(c.max_num_iterations, c.convergence_criterion, 1);
    kiss_icp::VoxelHashMap map(c.voxel_size, c.max_range, c.max_points_per_voxel);
    kiss_icp::AdaptiveThreshold threshold(c.initial_threshold, c.min_motion_th, c.max_range);
    const auto registration_points = [&](const Points& frame) {
        const Points down = kiss_icp::VoxelDownsample(frame, c.voxel_size * 0.5);
        return std::pair{kiss_icp::VoxelDownsample(down, c.voxel_size * 1.5), down};
    };

    if (o.pair > 0) {
        const std::size_t k = o.pair;
        const auto sweep_end = [&](std::size_t i) { return lidar(scans.at(i).frame + 1); };
        const auto deskewed = [&](std::size_t i) {
            const Sophus::SE3d motion = se3(sweep_end(i - 1).inverse() * sweep_end(i));
            return preprocessor.Preprocess(scans[i].points, scans[i].times, motion);
        };
        map.Update(registration_points(deskewed(k - 1)).second, se3(sweep_end(k - 1)));
        const Points source = registration_points(deskewed(k)).first;
        const Eigen::Isometry3d truth = sweep_end(k), previous = sweep_end(k - 1);
        const Eigen::Vector3d step = truth.translation() - previous.translation(), along = step.normalized();
        const double sigma = o.fixed_sigma > 0 ? o.fixed_sigma : c.initial_threshold;
        std::printf("pair %zu: true step %.3f m; %zu registration points, %zu of them ground\n", k,
                    step.norm(), source.size(),
                    std::size_t(std::count_if(source.begin(), source.end(), is_ground)));
        for (const double offset : {-step.norm(), -0.5, -0.2, 0.0, 0.2, 0.5, 1.0}) {
            Eigen::Isometry3d guess = truth;
            guess.translation() += offset * along;
            const Sophus::SE3d estimate =
                registration.AlignPointsToMap(source, map, se3(guess), 3 * sigma, o.kernel_factor * sigma);
            const Eigen::Vector3d error = estimate.translation() - truth.translation();
            std::printf("  start %+.2f m along the step: converged %+.3f m along it (|error| %.3f m)\n",
                        offset, error.dot(along), error.norm());
        }
        return 0;
    }

    Sophus::SE3d last_pose, last_delta;
    double sum_squares = 0, ground_share = 0;
    int compared = 0;
    for (const Scan& scan : scans) {
        const bool at_end = o.deskew && !scan.times.empty();
        const std::uint64_t when = scan.frame + (at_end ? 1 : 0);
        Sophus::SE3d pose;
        if (o.library) {
            pipeline.RegisterFrame(scan.points, scan.times);
            pose = pipeline.pose();
        } else {
            const auto [source, down] =
                registration_points(preprocessor.Preprocess(scan.points, scan.times, last_delta));
            ground_share += double(std::count_if(source.begin(), source.end(), is_ground)) / source.size();
            const double sigma = o.fixed_sigma > 0 ? o.fixed_sigma : threshold.ComputeThreshold();
            Sophus::SE3d guess = last_pose * last_delta;
            if (o.oracle_guess && &scan != &scans[0] && body.count(when)) guess = se3(lidar(when));
            pose = registration.AlignPointsToMap(source, map, guess, 3 * sigma, o.kernel_factor * sigma);
            threshold.UpdateModelDeviation(guess.inverse() * pose);
            map.Update(down, pose);
            last_delta = last_pose.inverse() * pose;
            last_pose = pose;
        }
        if (!body.count(when)) continue;
        sum_squares += (lidar(when).translation() - pose.translation()).squaredNorm();
        ++compared;
    }
    const Eigen::Vector3d end = last_pose.translation(), true_end = lidar(scans.back().frame).translation();
    std::printf("%d scans: RMS position error %.3f m; last estimate %.1f m from the start (truth %.1f m)",
                compared, std::sqrt(sum_squares / compared),
                (o.library ? pipeline.pose().translation() : end).norm(), true_end.norm());
    if (!o.library)
        std::printf("; ground %.0f%% of the registration points", 100 * ground_share / scans.size());
    std::printf("\n");
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "flat_ground: error: %s\n", e.what());
    return 1;
}
