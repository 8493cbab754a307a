#pragma once
#include <cstddef>
#include <cstdint>

namespace slamfuse::stream {

/// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), as in iSCSI, ext4 and MCAP's chunks.
/// crc32c("123456789") == 0xE3069283. Uses SSE4.2 when the CPU has it.
std::uint32_t crc32c(const void* data, std::size_t size, std::uint32_t crc = 0);

} // namespace slamfuse::stream
