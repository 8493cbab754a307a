#include "stream/png_chunks.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <zlib.h>

namespace slamfuse::stream {

namespace {

constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t big_endian32(const std::byte* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
           std::uint32_t(p[3]);
}

} // namespace

bool is_png(std::span<const std::byte> file) {
    return file.size() >= kSignature.size() &&
           std::memcmp(file.data(), kSignature.data(), kSignature.size()) == 0;
}

std::optional<std::string> png_chunk_error(std::span<const std::byte> file) {
    std::size_t at = kSignature.size();
    while (true) {
        const std::size_t left = file.size() - at;
        if (left < 12) return "cut off at byte " + std::to_string(file.size()) + ", before its IEND chunk";
        const std::uint32_t length = big_endian32(file.data() + at);
        const std::string type(reinterpret_cast<const char*>(file.data() + at + 4), 4);
        if (length > left - 12)
            return "chunk " + type + " at byte " + std::to_string(at) + " runs past the end of the file (" +
                   std::to_string(file.size()) + " bytes)";
        const auto* typed = reinterpret_cast<const Bytef*>(file.data() + at + 4);
        const uLong crc = crc32(crc32(0, nullptr, 0), typed, length + 4);
        if (crc != big_endian32(file.data() + at + 8 + length))
            return "chunk " + type + " at byte " + std::to_string(at) + ": CRC mismatch";
        if (type == "IEND") return std::nullopt;
        at += 12 + std::size_t{length};
    }
}

} // namespace slamfuse::stream
