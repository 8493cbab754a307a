#include "stream/image_header.hpp"

#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

namespace slamfuse::stream {
namespace {

constexpr std::array<unsigned char, 8> kPngSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

unsigned byte_at(std::span<const std::byte> f, std::size_t i) {
    return std::to_integer<unsigned>(f[i]);
}
std::uint32_t big_endian(std::span<const std::byte> f, std::size_t at, int bytes) {
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i)
        v = v << 8 | byte_at(f, at + i);
    return v;
}

/// PNG (ISO/IEC 15948): the signature, then the IHDR chunk: u32 length 13, "IHDR", u32 width, u32
/// height, u8 bit depth, u8 colour type (0 gray, 2 RGB, 3 palette, 4 gray+alpha, 6 RGBA), ...
EncodedHeader png_header(std::span<const std::byte> f) {
    if (f.size() < 8 + 8 + 13)
        throw std::invalid_argument("PNG data of " + std::to_string(f.size()) +
                                    " bytes is shorter than its header");
    if (big_endian(f, 8, 4) != 13 || std::memcmp(f.data() + 12, "IHDR", 4) != 0)
        throw std::invalid_argument("PNG data does not begin with an IHDR chunk");
    EncodedHeader h{ImageEncoding::Png, big_endian(f, 16, 4), big_endian(f, 20, 4), int(byte_at(f, 24)), 0};
    switch (byte_at(f, 25)) {
    case 0:
        h.channels = 1;
        break;
    case 2:
    case 3:
        h.channels = 3;
        break;
    case 4:
        h.channels = 2;
        break;
    case 6:
        h.channels = 4;
        break;
    default:
        throw std::invalid_argument("PNG colour type " + std::to_string(byte_at(f, 25)) + " is not valid");
    }
    if (h.width == 0 || h.height == 0) throw std::invalid_argument("PNG header says 0 pixels");
    return h;
}

/// JPEG (ITU T.81): SOI, then marker segments (FF, the marker, a big-endian length counting itself) up to
/// a start-of-frame (SOF0-3, 5-7, 9-11, 13-15): length, u8 precision, u16 height, u16 width, u8 components.
EncodedHeader jpeg_header(std::span<const std::byte> f) {
    std::size_t at = 2;
    while (true) {
        if (at >= f.size() || byte_at(f, at) != 0xFF)
            throw std::invalid_argument("JPEG data ends or breaks before its start-of-frame marker");
        while (at < f.size() && byte_at(f, at) == 0xFF) // the marker, after any fill bytes
            ++at;
        if (at >= f.size()) throw std::invalid_argument("JPEG data ends before its start-of-frame marker");
        const unsigned marker = byte_at(f, at++);
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue; // no length
        if (marker == 0xD9 || marker == 0xDA)
            throw std::invalid_argument("JPEG data has no start-of-frame marker before its scan");
        if (at + 2 > f.size()) throw std::invalid_argument("JPEG data is cut inside a marker");
        const std::size_t length = big_endian(f, at, 2);
        const bool sof =
            marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (sof) {
            if (length < 8 || at + 8 > f.size()) throw std::invalid_argument("JPEG start-of-frame is cut");
            EncodedHeader h{ImageEncoding::Jpeg, big_endian(f, at + 5, 2), big_endian(f, at + 3, 2),
                            int(byte_at(f, at + 2)), int(byte_at(f, at + 7))};
            if (h.height == 0)
                throw std::invalid_argument("JPEG height given later (DNL marker) is not supported");
            if (h.width == 0) throw std::invalid_argument("JPEG header says 0 pixels wide");
            return h;
        }
        if (length < 2)
            throw std::invalid_argument("JPEG marker segment of length " + std::to_string(length));
        at += length;
    }
}

} // namespace

ImageEncoding sniff_encoding(std::span<const std::byte> f) {
    if (f.size() >= kPngSignature.size() &&
        std::memcmp(f.data(), kPngSignature.data(), kPngSignature.size()) == 0)
        return ImageEncoding::Png;
    if (f.size() >= 3 && byte_at(f, 0) == 0xFF && byte_at(f, 1) == 0xD8 && byte_at(f, 2) == 0xFF)
        return ImageEncoding::Jpeg;
    return ImageEncoding::Raw;
}

EncodedHeader read_encoded_header(std::span<const std::byte> f) {
    switch (sniff_encoding(f)) {
    case ImageEncoding::Png:
        return png_header(f);
    case ImageEncoding::Jpeg:
        return jpeg_header(f);
    case ImageEncoding::Raw:
        break;
    }
    throw std::invalid_argument("neither a PNG nor a JPEG file (no signature)");
}

} // namespace slamfuse::stream
