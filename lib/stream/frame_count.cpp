#include "stream/frame_count.hpp"

#include "stream/format.hpp"
#include "stream/writer.hpp"

#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace slamfuse::stream {

bool FrameCounter::add(std::uint32_t type, std::uint64_t frame_id) {
    if (!is_sensor_data(type) || frame_id == kNoFrame) return false;
    if (frames_ > 0 && frame_id <= last_) return false;
    last_ = frame_id;
    ++frames_;
    return true;
}

std::optional<std::uint64_t> count_frames(int fd) {
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    const off_t start = ::lseek(fd, 0, SEEK_CUR);
    if (start < 0) return std::nullopt;
    const std::uint64_t end = static_cast<std::uint64_t>(st.st_size);
    FileHeader file{};
    std::uint64_t at = static_cast<std::uint64_t>(start);
    if (::pread(fd, &file, sizeof file, static_cast<off_t>(at)) != sizeof file ||
        std::memcmp(file.magic.data(), kMagic.data(), kMagic.size()) != 0 || file.crc != header_crc(file))
        return std::nullopt;
    at += sizeof file;
    FrameCounter counter;
    for (RecordHeader h{}; at + sizeof h <= end; at += sizeof h + padded(h.payload_size)) {
        if (::pread(fd, &h, sizeof h, static_cast<off_t>(at)) != sizeof h || h.header_crc != header_crc(h) ||
            h.payload_size > end - at)
            return std::nullopt;
        if (h.type == static_cast<std::uint32_t>(RecordType::End)) return counter.frames();
        counter.add(h.type, h.frame_id);
    }
    return std::nullopt; // no end record: a truncated stream
}

} // namespace slamfuse::stream
