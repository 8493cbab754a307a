#include "run_output.hpp"

#include "stream/reader.hpp"

#include <fcntl.h>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace slamfuse::test {

RunOutput read_run_output(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) throw std::runtime_error("cannot open " + path);
    RunOutput out;
    try {
        stream::Reader reader(fd);
        std::set<std::uint16_t> estimates;
        while (const stream::Record* rec = reader.next()) {
            if (rec->type() == stream::RecordType::SensorInfo) {
                const auto info = stream::decode<stream::SensorInfo>(*rec);
                if (info.kind == stream::SensorKind::Estimate) estimates.insert(info.id);
            }
            if (rec->type() == stream::RecordType::EstimatedPose && estimates.count(rec->header.sensor_id))
                out.poses[rec->header.frame_id] = stream::decode<stream::PoseRecord>(*rec).pose;
            if (rec->type() == stream::RecordType::Event) {
                const stream::Event e = stream::decode<stream::Event>(*rec);
                out.events[rec->header.frame_id].push_back(e.kind);
                out.messages[rec->header.frame_id].push_back(e.message);
            }
        }
        out.complete = reader.complete();
    } catch (...) {
        ::close(fd);
        throw;
    }
    ::close(fd);
    return out;
}

} // namespace slamfuse::test
