#pragma once
// Compressed streams (.slf.gz, .slf.xz, .slf.zst): which compression a file name or the first bytes show,
// and the streaming codecs, which live in the module slamfuse-compression.so (Boost.Iostreams, zlib,
// liblzma, libzstd), loaded on the first compressed input or output (docs/stream-format.md, "Compressed
// files").
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace slamfuse::stream {

enum class Compression : std::uint8_t { None, Gzip, Xz, Zstd };

/// "none", "gzip", "xz", "zstd".
std::string_view compression_name(Compression compression);
/// The inverse of compression_name; std::nullopt for any other word.
std::optional<Compression> parse_compression(std::string_view name);
/// By the file name's suffix: `.gz` gzip, `.xz` xz, `.zst` zstd; else None.
Compression compression_of_path(std::string_view path);
/// By the first bytes: gzip `1F 8B`, xz `FD 37 7A 58 5A 00`, zstd `28 B5 2F FD` (RFC 1952, the xz file
/// format 1.1.0, RFC 8878); else None (a slamfuse stream begins with 0x89).
Compression compression_of_magic(std::span<const std::byte> first);
/// Bytes compression_of_magic needs to tell every format apart.
inline constexpr std::size_t kCompressionMagicSize = 6;

/// A streaming decompressor. read() returns every byte that can be decompressed before a fault, and only
/// then 0 with the reason in status(): End (the compressed data ended where its format says it ends),
/// Truncated (the input ended inside it), Corrupt (message() says what the library found).
class Decoder {
  public:
    enum class Status { Reading, End, Truncated, Corrupt };
    virtual ~Decoder() = default;
    /// Up to `size` decompressed bytes into `out`; 0 only when status() is no longer Reading. Read errors of
    /// the descriptor throw std::system_error.
    virtual std::size_t read(std::byte* out, std::size_t size) = 0;
    Status status() const { return status_; }
    const std::string& message() const { return message_; }

  protected:
    Status status_ = Status::Reading;
    std::string message_;
};

/// A streaming compressor writing to a file descriptor. Write errors throw std::system_error (EPIPE too).
class Encoder {
  public:
    virtual ~Encoder() = default;
    virtual void write(std::span<const std::byte> bytes) = 0;
    /// Ends the compressed data (its trailer goes out); nothing may be written after it.
    virtual void finish() = 0;
};

/// The table of module "compression".
struct CompressionModule {
    /// Decompresses `compression` from `fd`, whose first bytes the caller has already read into `prefix`.
    std::unique_ptr<Decoder> (*decoder)(Compression compression, int fd, std::vector<std::byte> prefix);
    /// Compresses into `fd` at Boost.Iostreams' default levels (gzip 6, xz 2, zstd 3).
    std::unique_ptr<Encoder> (*encoder)(Compression compression, int fd);
};

/// Through the module (loaded on the first call; a module that cannot be loaded throws
/// modules::ModuleError).
std::unique_ptr<Decoder> open_decoder(Compression compression, int fd, std::vector<std::byte> prefix);
std::unique_ptr<Encoder> open_encoder(Compression compression, int fd);

} // namespace slamfuse::stream
