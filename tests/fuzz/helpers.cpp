#include "helpers.hpp"

#include "stream/stage.hpp"
#include "stream/writer.hpp"

#include <stdexcept>
#include <unistd.h>

namespace slamfuse::test {

int bytes_fd(const std::vector<std::byte>& bytes) {
    std::FILE* f = std::tmpfile();
    if (!f) throw std::runtime_error("tmpfile");
    const int fd = ::dup(::fileno(f));
    std::fclose(f);
    if (::write(fd, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size()))
        throw std::runtime_error("write");
    ::lseek(fd, 0, SEEK_SET);
    return fd;
}

namespace {
std::vector<std::byte> drain(int fd) {
    std::vector<std::byte> out(static_cast<std::size_t>(::lseek(fd, 0, SEEK_END)));
    ::lseek(fd, 0, SEEK_SET);
    if (::read(fd, out.data(), out.size()) != static_cast<ssize_t>(out.size()))
        throw std::runtime_error("read");
    ::close(fd);
    return out;
}
} // namespace

std::vector<OwnedRecord> read_records(const std::vector<std::byte>& bytes) {
    const int fd = bytes_fd(bytes);
    std::vector<OwnedRecord> out;
    {
        stream::Reader reader(fd);
        while (const auto* r = reader.next())
            out.push_back({r->header, {r->payload.begin(), r->payload.end()}});
    }
    ::close(fd);
    return out;
}

std::vector<std::byte> fuzz_bytes(const std::string& config_json, const std::vector<std::byte>& input) {
    const fuzz::Config config = fuzz::parse_config(config_json);
    const int in = bytes_fd(input);
    std::optional<fuzz::StreamIndex> index;
    std::map<std::uint16_t, stream::SensorInfo> sensors;
    {
        stream::Reader probe(in);
        index = fuzz::build_index(probe);
        sensors = probe.sensors();
    }
    ::lseek(in, 0, SEEK_SET);
    const int out_fd = bytes_fd({});
    {
        stream::Reader reader(in);
        fuzz::Fuzzer fuzzer(config, index);
        fuzzer.bind_all(sensors);
        stream::Writer writer(out_fd);
        stream::StageOutput out(writer, {"test", "0", {}, "2026-01-01T00:00:00Z"});
        while (const auto* r = reader.next())
            fuzzer.process(*r, reader, out);
        out.finish();
    }
    ::close(in);
    return drain(out_fd);
}

std::vector<OwnedRecord> of_sensor(const std::vector<OwnedRecord>& records, std::uint16_t sensor,
                                   std::uint32_t type) {
    std::vector<OwnedRecord> out;
    for (const auto& r : records)
        if (r.header.sensor_id == sensor && r.header.type == type) out.push_back(r);
    return out;
}

} // namespace slamfuse::test
