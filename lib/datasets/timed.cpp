#include "datasets/timed.hpp"

#include "datasets/frames.hpp"
#include "datasets/output.hpp"
#include "datasets/text.hpp"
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
