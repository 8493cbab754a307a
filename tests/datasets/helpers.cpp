#include "helpers.hpp"

#include "stream/writer.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace slamfuse::test {

std::vector<const Rec*> Converted::of(stream::RecordType type, std::uint16_t sensor) const {
    std::vector<const Rec*> out;
    for (const Rec& r : records)
        if (r.type == type && r.meta.sensor_id == sensor) out.push_back(&r);
    return out;
}

const stream::SensorInfo& Converted::sensor(const std::string& name) const {
    for (const auto& [id, s] : sensors)
        if (s.name == name && s.kind != stream::SensorKind::GroundTruth) return s;
    for (const auto& [id, s] : sensors)
        if (s.name == name) return s;
    throw std::runtime_error("no sensor " + name);
}

Converted read_stream_file(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY);
    REQUIRE(fd >= 0);
    Converted c;
    {
        stream::Reader reader(fd);
        while (const stream::Record* r = reader.next()) {
            const auto t = r->type();
            if (t == stream::RecordType::StreamInfo || t == stream::RecordType::SensorInfo ||
                t == stream::RecordType::Provenance)
                continue;
            c.records.push_back({t, r->meta(), {r->payload.begin(), r->payload.end()}});
        }
        c.info = reader.info();
        c.sensors = reader.sensors();
        c.complete = reader.complete();
    }
    ::close(fd);
    return c;
}

Converted convert(const std::function<datasets::ConvertReport(datasets::ConvertContext&)>& reader) {
    const std::string path = temp_dir() + "/converted.slf";
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(fd >= 0);
    datasets::ConvertReport report;
    {
        stream::Writer writer(fd);
        datasets::ConvertContext context{writer, stream::Provenance{"test", "0", {}, "2000-01-01T00:00:00Z"}};
        report = reader(context);
        writer.finish();
    }
    ::close(fd);
    Converted c = read_stream_file(path);
    c.warnings = report.warnings;
    c.frames = report.frames;
    return c;
}

namespace {
stream::Record as_record(const Rec& r) {
    stream::Record rec;
    rec.header.type = static_cast<std::uint32_t>(r.type);
    rec.header.payload_size = r.payload.size();
    rec.header.sensor_id = r.meta.sensor_id;
    rec.header.frame_id = r.meta.frame_id;
    rec.header.stamp_ns = r.meta.stamp_ns;
    rec.payload = r.payload;
    return rec;
}
} // namespace

stream::PoseRecord pose_of(const Rec& r) {
    return stream::decode<stream::PoseRecord>(as_record(r));
}
stream::Image image_of(const Rec& r) {
    return stream::decode<stream::Image>(as_record(r));
}
std::vector<stream::Point> points_of(const Rec& r) {
    const auto c = stream::decode<stream::PointCloud>(as_record(r));
    return {c.points.begin(), c.points.end()};
}
std::vector<stream::ImuSample> imu_of(const Rec& r) {
    const auto b = stream::decode<stream::ImuBatch>(as_record(r));
    return {b.samples.begin(), b.samples.end()};
}

std::vector<std::vector<std::string>> text_rows(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in.good());
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        for (char& ch : line)
            if (ch == ',' || ch == '\r') ch = ' ';
        std::istringstream ss(line);
        std::vector<std::string> f;
        for (std::string w; ss >> w;)
            f.push_back(w);
        if (!f.empty()) rows.push_back(f);
    }
    return rows;
}

std::int64_t seconds_text_to_ns(const std::string& text) {
    const auto dot = text.find('.');
    std::string frac = dot == std::string::npos ? "" : text.substr(dot + 1);
    frac.resize(9, '0');
    return std::stoll(text.substr(0, dot)) * 1'000'000'000 + std::stoll(frac);
}

} // namespace slamfuse::test
