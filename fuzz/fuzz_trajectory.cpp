// libFuzzer target: the trajectory text readers (lib/geometry/trajectory_io.hpp) as slam-eval calls them:
// TUM, KITTI and EuRoC, each forced and detected (auto), with and without a KITTI times file. The input
// is the trajectory file; when it holds a line "#times", the text after that line is the times file (the
// line is a comment to the readers, so a real file with a real times file appended is a seed). Any input
// ends in a TrajectoryError or in a trajectory that keeps the documented checks (finite poses, rotations,
// one stamp a pose, strictly increasing); anything else is a finding.
#include "geometry/trajectory_io.hpp"
#include "memory_file.hpp"

#include <string_view>

using namespace slamfuse::geometry;

namespace {

/// What trajectory_io.hpp promises of a trajectory it returns; a broken promise aborts (a finding).
void check_promises(const Trajectory& t) {
    if (t.has_stamps() && t.stamps_ns.size() != t.size()) __builtin_trap();
    for (std::size_t i = 1; i < t.stamps_ns.size(); ++i)
        if (t.stamps_ns[i] <= t.stamps_ns[i - 1]) __builtin_trap();
    for (const Pose3& T : t.poses) {
        if (!T.matrix().allFinite()) __builtin_trap();
        const double orth = (T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm();
        if (!(orth <= 1e-2)) __builtin_trap(); // the KITTI reader's limit; TUM and EuRoC are exact
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    constexpr std::string_view kTimesLine = "\n#times\n";
    const std::size_t split = input.find(kTimesLine);
    const slamfuse::fuzzing::MemoryFile poses(std::string(input.substr(0, split)));
    const slamfuse::fuzzing::MemoryFile times(split == std::string_view::npos
                                                  ? std::string()
                                                  : std::string(input.substr(split + kTimesLine.size())));
    if (!poses.ok() || !times.ok()) return 0;
    for (TrajectoryFormat format :
         {TrajectoryFormat::Auto, TrajectoryFormat::Tum, TrajectoryFormat::Kitti, TrajectoryFormat::Euroc}) {
        for (bool with_times : {false, true}) {
            if (with_times && split == std::string_view::npos) continue;
            std::vector<std::string> warnings;
            ReadOptions options;
            options.format = format;
            options.warnings = &warnings;
            if (with_times) options.times_path = times.path();
            try {
                check_promises(read_trajectory(poses.path(), options));
            } catch (const TrajectoryError&) {
            }
        }
    }
    return 0;
}
