#include "stream/reader.hpp"

#include "stream/crc32c.hpp"
#include "stream/error.hpp"
#include "stream/source.hpp"
#include "stream/writer.hpp"

#include <cstring>

namespace slamfuse::stream {
namespace {

std::string hex(std::uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", v);
    return buf;
}

// The magic as a text-mode transfer leaves it (CR LF -> LF).
constexpr unsigned char kMangledMagic[] = {0x89, 'S', 'L', 'F', '\n', 0x1A, '\n'};

} // namespace

Reader::Reader(int fd, ReaderOptions options)
    : source_(open_source(fd, options.allow_mmap, options.block_size)), options_(options) {}

Reader::~Reader() = default;

bool Reader::mapped() const {
    return source_->mapped();
}

const SensorInfo& Reader::sensor(std::uint16_t id) const {
    auto it = sensors_.find(id);
    if (it == sensors_.end()) throw StreamError("no sensor " + std::to_string(id) + " declared", good_bytes_);
    return it->second;
}

void Reader::read_file_header() {
    const std::size_t got = source_->ensure(sizeof(FileHeader));
    // A compressed input cut before its file header's end: a truncation, not an empty or foreign input.
    const std::string note = got < sizeof(FileHeader) ? source_->truncation_note() : std::string();
    if (got == 0 && note.empty()) throw StreamError("empty input: expected a slamfuse stream", 0);
    const auto* bytes = reinterpret_cast<const unsigned char*>(source_->data());
    if (!note.empty() && std::memcmp(bytes, kMagic.data(), std::min(got, kMagic.size())) == 0)
        throw StreamError("truncated file header: " + std::to_string(got) + " of 64 bytes" + note, 0);
    if (got >= 7 && std::memcmp(bytes, kMangledMagic, sizeof kMangledMagic) == 0)
        throw StreamError("bad magic: the stream was mangled by a text-mode transfer (CR LF became LF)", 0);
    if (got < kMagic.size() || std::memcmp(bytes, kMagic.data(), kMagic.size()) != 0)
        throw StreamError("bad magic: not a slamfuse stream", 0);
    if (got < sizeof(FileHeader))
        throw StreamError("truncated file header: " + std::to_string(got) + " of 64 bytes", 0);
    FileHeader h;
    std::memcpy(&h, bytes, sizeof h);
    if (h.major != kVersionMajor)
        throw StreamError("unsupported stream version " + std::to_string(h.major) + "." +
                              std::to_string(h.minor) + " (this build reads " +
                              std::to_string(kVersionMajor) + ".x)",
                          8);
    if (h.crc != header_crc(h)) throw StreamError("corrupt file header (CRC mismatch)", 0);
    if (h.header_size != sizeof(FileHeader))
        throw StreamError("file header size " + std::to_string(h.header_size) + ", expected 64", 12);
    minor_ = h.minor;
    source_->consume(sizeof(FileHeader));
    good_bytes_ = sizeof(FileHeader);
}

const Record* Reader::next() {
    if (complete_) return nullptr;
    if (good_bytes_ == 0) read_file_header();

    const std::uint64_t at = source_->position();
    const std::size_t got = source_->ensure(sizeof(RecordHeader));
    if (got == 0)
        throw StreamError("truncated stream: it ends after " + std::to_string(records_) +
                              " records without an end record" + source_->truncation_note(),
                          at);
    if (got < sizeof(RecordHeader))
        throw StreamError("truncated record header: " + std::to_string(got) + " of 64 bytes" +
                              source_->truncation_note(),
                          at);

    RecordHeader h;
    source_->copy(&h, sizeof h);
    if (h.header_crc != header_crc(h)) throw StreamError("corrupt record header (CRC mismatch)", at);
    if (h.payload_size > options_.max_payload)
        throw StreamError("record claims a payload of " + std::to_string(h.payload_size) +
                              " bytes, above the cap of " + std::to_string(options_.max_payload),
                          at);
    const std::uint64_t total = sizeof(RecordHeader) + padded(h.payload_size);
    const std::size_t have = source_->ensure(static_cast<std::size_t>(total));
    if (have < total)
        throw StreamError("truncated " + type_name(h.type) + " record: its header says " +
                              std::to_string(h.payload_size) + " payload bytes, " +
                              std::to_string(have > sizeof h ? have - sizeof h : 0) + " are present" +
                              source_->truncation_note(),
                          at);

    current_.header = h;
    current_.offset = at;
    current_.payload = {source_->data() + sizeof(RecordHeader), static_cast<std::size_t>(h.payload_size)};
    current_.file_fd = source_->file_fd();
    current_.file_offset = source_->file_offset() + sizeof(RecordHeader);
    check_record(current_);
    source_->consume(static_cast<std::size_t>(total));
    good_bytes_ = at + total;
    ++records_;

    if (current_.type() == RecordType::End) {
        source_->finish(); // a compressed input: its compressed data must end whole too
        complete_ = true;
        return nullptr;
    }
    return &current_;
}

void Reader::check_record(const Record& r) {
    const RecordHeader& h = r.header;
    if (h.sequence != records_)
        throw StreamError("record sequence " + std::to_string(h.sequence) + ", expected " +
                              std::to_string(records_) + ": records were lost, repeated or reordered",
                          r.offset);
    if (!is_known(h.type) && !is_ancillary(h.type))
        throw StreamError("unknown critical record type " + hex(h.type) + " (written by a newer slamfuse?)",
                          r.offset);
    if ((h.flags & kFlagPayloadCrc) && options_.verify_payload_crc &&
        crc32c(r.payload.data(), r.payload.size()) != h.payload_crc)
        throw StreamError("corrupt " + type_name(h.type) + " payload (CRC mismatch)", r.offset);

    const auto type = r.type();
    if (records_ == 0 && type != RecordType::StreamInfo)
        throw StreamError("the first record is " + type_name(h.type) + ", expected stream-info", r.offset);
    switch (type) {
    case RecordType::StreamInfo:
        if (records_ != 0) throw StreamError("a second stream-info record", r.offset);
        info_ = decode<StreamInfo>(r);
        break;
    case RecordType::SensorInfo: {
        SensorInfo s = decode<SensorInfo>(r);
        if (s.id != h.sensor_id || s.id == kNoSensor)
            throw StreamError("sensor-info for id " + std::to_string(s.id) + " in a record of sensor " +
                                  std::to_string(h.sensor_id),
                              r.offset);
        auto [it, inserted] = sensors_.try_emplace(s.id, s);
        if (!inserted && !(it->second == s))
            throw StreamError("sensor " + std::to_string(s.id) + " redeclared differently", r.offset);
        break;
    }
    case RecordType::End: {
        const End e = decode<End>(r);
        if (e.records != records_)
            throw StreamError("end record counts " + std::to_string(e.records) + " records, the stream has " +
                                  std::to_string(records_),
                              r.offset);
        break;
    }
    default:
        if (is_sensor_data(h.type) && !sensors_.contains(h.sensor_id))
            throw StreamError(
                type_name(h.type) + " record of undeclared sensor " + std::to_string(h.sensor_id), r.offset);
    }
}

} // namespace slamfuse::stream
