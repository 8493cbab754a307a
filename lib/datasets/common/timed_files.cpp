#include "datasets/common/timed_files.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/text.hpp"
#include "geometry/trajectory_io.hpp"

namespace slamfuse::datasets {

FileList read_file_list(const std::string& path, const std::string& base, bool ns) {
    require_file(path, "index file");
    FileList list;
    for (const Line& l : read_lines(path)) {
        const auto f = split_fields(l.text);
        if (f.size() != 2) throw DatasetError(at(path, l.number) + ": expected 'timestamp file'");
        try {
            list.stamps.push_back(ns ? parse_int_ns(f[0]) : parse_seconds_ns(f[0]));
        } catch (const std::invalid_argument& e) {
            throw DatasetError(at(path, l.number) + ": " + e.what());
        }
        list.files.push_back(join(base, f[1]));
        require_file(list.files.back(), "image (listed in " + path + ":" + std::to_string(l.number) + ")");
    }
    require_increasing(list.stamps, path);
    return list;
}

void require_same_stamps(const FileList& left, const std::string& left_name, const FileList& right,
                         const std::string& right_name) {
    if (right.stamps.size() != left.stamps.size())
        throw DatasetError(right_name + ": " + std::to_string(right.stamps.size()) + " images, " + left_name +
                           " has " + std::to_string(left.stamps.size()));
    for (std::size_t i = 0; i < left.stamps.size(); ++i)
        if (right.stamps[i] != left.stamps[i])
            throw DatasetError(right_name + ": image " + std::to_string(i + 1) + " at " +
                               std::to_string(right.stamps[i]) + " ns, " + left_name + "'s at " +
                               std::to_string(left.stamps[i]));
}

std::vector<stream::ImuSample> read_imu_file(const std::string& path, const ImuColumns& layout,
                                             std::vector<std::int64_t>& stamps) {
    std::vector<stream::ImuSample> imu;
    for (const Line& l : read_lines(path)) {
        const auto f = split_fields(l.text);
        if (f.size() != layout.columns)
            throw DatasetError(at(path, l.number) + ": expected " + layout.expected);
        const auto v = parse_numbers(l, path);
        stream::ImuSample s{};
        try {
            s.stamp_ns = layout.parse_stamp(f[layout.stamp]);
        } catch (const std::invalid_argument& e) {
            throw DatasetError(at(path, l.number) + ": " + e.what());
        }
        const std::size_t g = layout.first_gyro;
        s.gyro = {v[g], v[g + 1], v[g + 2]};
        s.accel = {v[g + 3], v[g + 4], v[g + 5]};
        imu.push_back(s);
        stamps.push_back(s.stamp_ns);
    }
    require_increasing(stamps, path);
    return imu;
}

geometry::Trajectory read_ground_truth(const std::string& path) {
    require_file(path, "ground-truth file");
    try {
        geometry::Trajectory t = geometry::read_trajectory(path);
        if (!t.has_stamps()) throw DatasetError(path + ": ground truth without timestamps");
        return t;
    } catch (const geometry::TrajectoryError& e) {
        throw DatasetError(e.what());
    }
}

void write_poses(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame,
                 const geometry::Trajectory& gt, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
        write_pose(writer, sensor, frame, gt.stamps_ns[i], geometry::to_stream(gt.poses[i]));
}

void write_imu(stream::Writer& writer, std::uint16_t sensor, std::uint64_t frame, std::int64_t frame_stamp,
               const std::vector<stream::ImuSample>& samples, std::size_t begin, std::size_t end) {
    if (begin == end) return;
    writer.write(stream::RecordMeta{sensor, frame, frame_stamp},
                 stream::ImuBatch{std::span(samples).subspan(begin, end - begin)});
}

} // namespace slamfuse::datasets
