#include "datasets/common/timed_files.hpp"

#include "geometry/trajectory_io.hpp"

namespace slamfuse::datasets {

FileList read_file_list(const std::string& path, const std::string& base, const IndexColumns& layout) {
    require_file(path, "index file");
    FileList list;
    for (const Line& l : read_lines(path)) {
        const auto f = split_fields(l.text);
        if (f.size() != layout.columns)
            throw DatasetError(at(path, l.number) + ": expected " + layout.expected);
        list.stamps.push_back(stamp_at(layout.parse, f[layout.stamp], path, l.number));
        list.files.push_back(join(base, f[layout.file]));
        require_file(list.files.back(), "image (listed in " + at(path, l.number) + ")");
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

ImuSamples read_imu_file(const std::string& path, const ImuColumns& layout) {
    ImuSamples imu;
    for (const Line& l : read_lines(path)) {
        const auto f = split_fields(l.text);
        if (f.size() != layout.columns)
            throw DatasetError(at(path, l.number) + ": expected " + layout.expected);
        const auto v = parse_numbers(l, path);
        stream::ImuSample s{};
        s.stamp_ns = stamp_at(layout.parse_stamp, f[layout.stamp], path, l.number);
        const std::size_t g = layout.first_gyro;
        s.gyro = {v[g], v[g + 1], v[g + 2]};
        s.accel = {v[g + 3], v[g + 4], v[g + 5]};
        imu.samples.push_back(s);
        imu.stamps.push_back(s.stamp_ns);
    }
    require_increasing(imu.stamps, path);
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

} // namespace slamfuse::datasets
