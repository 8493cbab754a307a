#pragma once
// A PNG file's chunk structure checked before libpng sees it: libpng prints its own "libpng error: ..."
// line to stderr for a corrupt file before returning, so a bit flip or a cut-off file would give two lines
// where the tools give one. Layout (PNG spec, section 5): the 8-byte signature, then chunks of a 4-byte
// big-endian length, a 4-byte type, the data and a CRC-32 (ISO 3309, zlib's) of type and data, up to IEND.
#include <cstddef>
#include <optional>
#include <span>
#include <string>

namespace slamfuse::stream {

/// Whether `file` starts with the PNG signature.
bool is_png(std::span<const std::byte> file);

/// What is wrong with a PNG's chunks ("chunk IDAT at byte 57: CRC mismatch"), or nothing.
std::optional<std::string> png_chunk_error(std::span<const std::byte> file);

} // namespace slamfuse::stream
