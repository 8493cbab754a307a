#include "stream/compression.hpp"

#include "modules/modules.hpp"

#include <array>
#include <cstring>

namespace slamfuse::stream {
namespace {

struct Known {
    Compression compression;
    std::string_view name, suffix;
    std::array<unsigned char, kCompressionMagicSize> magic;
    std::size_t magic_size;
};
constexpr Known kKnown[] = {
    {Compression::Gzip, "gzip", ".gz", {0x1F, 0x8B}, 2},
    {Compression::Xz, "xz", ".xz", {0xFD, '7', 'z', 'X', 'Z', 0x00}, 6},
    {Compression::Zstd, "zstd", ".zst", {0x28, 0xB5, 0x2F, 0xFD}, 4},
};

const CompressionModule& codecs() {
    return modules::get<CompressionModule>("compression");
}

} // namespace

std::string_view compression_name(Compression compression) {
    for (const Known& k : kKnown)
        if (k.compression == compression) return k.name;
    return "none";
}

std::optional<Compression> parse_compression(std::string_view name) {
    if (name == "none") return Compression::None;
    for (const Known& k : kKnown)
        if (k.name == name) return k.compression;
    return std::nullopt;
}

Compression compression_of_path(std::string_view path) {
    for (const Known& k : kKnown)
        if (path.ends_with(k.suffix)) return k.compression;
    return Compression::None;
}

Compression compression_of_magic(std::span<const std::byte> first) {
    for (const Known& k : kKnown)
        if (first.size() >= k.magic_size && std::memcmp(first.data(), k.magic.data(), k.magic_size) == 0)
            return k.compression;
    return Compression::None;
}

std::unique_ptr<Decoder> open_decoder(Compression compression, int fd, std::vector<std::byte> prefix) {
    return codecs().decoder(compression, fd, std::move(prefix));
}

std::unique_ptr<Encoder> open_encoder(Compression compression, int fd) {
    return codecs().encoder(compression, fd);
}

} // namespace slamfuse::stream
