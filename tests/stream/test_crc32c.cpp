#include "stream/crc32c.hpp"

#include <doctest/doctest.h>
#include <string>

using slamfuse::stream::crc32c;

TEST_CASE("crc32c matches the published check values") {
    // Check value of CRC-32C (Castagnoli) from the CRC catalogue; RFC 3720 B.4 vectors for 32 zero / 0xFF
    // bytes.
    const std::string nine = "123456789";
    CHECK(crc32c(nine.data(), nine.size()) == 0xE3069283u);
    const std::string zeros(32, '\0'), ones(32, '\xFF');
    CHECK(crc32c(zeros.data(), zeros.size()) == 0x8A9136AAu);
    CHECK(crc32c(ones.data(), ones.size()) == 0x62A8AB43u);
    CHECK(crc32c(nullptr, 0) == 0u);
}

TEST_CASE("crc32c can be computed in pieces") {
    const std::string text = "The quick brown fox jumps over the lazy dog, again and again and again.";
    const auto whole = crc32c(text.data(), text.size());
    for (std::size_t cut = 0; cut <= text.size(); ++cut)
        CHECK(crc32c(text.data() + cut, text.size() - cut, crc32c(text.data(), cut)) == whole);
}
