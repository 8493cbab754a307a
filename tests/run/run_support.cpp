#include "run_support.hpp"

#include "sample_streams.hpp"
#include "stream/reader.hpp"

#include <fcntl.h>
#include <unistd.h>

namespace slamfuse::test {

template <class T> T Rec::as() const {
    stream::Record r;
    r.header = header;
    r.payload = payload;
    return stream::decode<T>(r);
}
template stream::PoseRecord Rec::as<stream::PoseRecord>() const;
template stream::Timing Rec::as<stream::Timing>() const;
template stream::Event Rec::as<stream::Event>() const;
template stream::SensorInfo Rec::as<stream::SensorInfo>() const;

std::vector<const Rec*> Output::of(stream::RecordType type) const {
    std::vector<const Rec*> found;
    for (const Rec& r : records)
        if (r.type() == type) found.push_back(&r);
    return found;
}

Output read_output(const std::string& path) {
    Output out;
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) throw std::runtime_error("cannot open " + path);
    try {
        stream::Reader reader(fd);
        while (const stream::Record* r = reader.next())
            out.records.push_back({r->header, {r->payload.begin(), r->payload.end()}});
        out.complete = reader.complete();
    } catch (const std::exception& e) {
        out.error = e.what();
    }
    ::close(fd);
    return out;
}

std::string sample_file(std::uint32_t frames, std::uint32_t width, std::uint32_t height) {
    SampleSpec spec;
    spec.frames = frames;
    spec.width = width;
    spec.height = height;
    const std::string path = temp_dir() + "/sample.slf";
    write_file(path, sample_bytes(spec));
    return path;
}

} // namespace slamfuse::test
