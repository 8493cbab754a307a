#pragma once
// SHA-256 (FIPS 180-4) of bytes and of files: the input hashes a result records.
#include <cstddef>
#include <cstdint>
#include <string>

namespace slamfuse::stream {

/// Lower-case hex digest of `size` bytes.
std::string sha256_hex(const void* data, std::size_t size);
/// Lower-case hex digest of a file's contents, read in blocks; `bytes` gets its size. Throws
/// std::runtime_error when the file cannot be read.
std::string sha256_file(const std::string& path, std::uint64_t* bytes = nullptr);

} // namespace slamfuse::stream
