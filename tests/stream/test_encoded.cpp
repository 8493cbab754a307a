// Encoded images (stream 1.1): a PNG or JPEG file's bytes as an image record's payload. The files are made
// here with OpenCV's encoder from pixels known by construction; their headers are read without decoding
// and checked against what was encoded, the records are read back on both reader paths, and their pixels
// (stream::pixels) are the encoded pixels exactly (PNG) or within JPEG's loss. A 1.0 reader's view (the
// encoding field taken as reserved), an unknown encoding, a payload whose header disagrees with its
// sub-header and a corrupt payload are refused with a StreamError.
#include "read_paths.hpp"
#include "stream/error.hpp"
#include "stream/image_header.hpp"
#include "stream/pixels.hpp"
#include "stream/writer.hpp"

#include <cstring>
#include <doctest/doctest.h>
#include <fcntl.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

using namespace slamfuse;
using namespace slamfuse::stream;

namespace {

/// Pixel (x, y) of channel c: a pattern with edges and gradients (values known by construction).
cv::Mat pattern(int width, int height, int type) {
    cv::Mat m(height, width, type);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < m.channels(); ++c) {
                const int v = (x * 7 + y * 3 + c * 50) % 256 + ((x / 8 + y / 8) % 2) * 40;
                if (m.depth() == CV_16U)
                    m.ptr<std::uint16_t>(y)[x * m.channels() + c] = static_cast<std::uint16_t>(v * 200 + x);
                else
                    m.ptr<std::uint8_t>(y)[x * m.channels() + c] = static_cast<std::uint8_t>(v % 256);
            }
    return m;
}

std::vector<std::byte> file_of(const cv::Mat& m, const std::string& ext) {
    std::vector<unsigned char> bytes;
    REQUIRE(cv::imencode(ext, m, bytes));
    const auto* p = reinterpret_cast<const std::byte*>(bytes.data());
    return {p, p + bytes.size()};
}

Image encoded_view(const std::vector<std::byte>& file, ImageEncoding encoding, std::uint32_t width,
                   std::uint32_t height, PixelFormat format) {
    Image image{width, height, 0, format, 0, reinterpret_cast<const std::uint8_t*>(file.data())};
    image.encoding = encoding;
    image.encoded_size = file.size();
    return image;
}

/// A stream of one camera sensor and the given image records of it (frames 0, 1, ...).
std::vector<std::byte> stream_of(const std::vector<Image>& images, RecordType type = RecordType::Image) {
    const std::string path = test::temp_dir() + "/encoded.slf";
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(fd >= 0);
    {
        Writer writer(fd);
        writer.write(StreamInfo{"test", "encoded", "", {}});
        SensorInfo camera;
        camera.id = 0;
        camera.kind = type == RecordType::Depth ? SensorKind::Depth : SensorKind::Camera;
        camera.name = "cam";
        writer.write(camera);
        for (std::size_t f = 0; f < images.size(); ++f)
            writer.write(type, {0, f, static_cast<std::int64_t>(f) * 1000}, encode(images[f]));
        writer.finish();
    }
    ::close(fd);
    return test::read_file(path);
}

/// The payload of the first image record (offset 64 past the file header, then stream info and sensor).
std::size_t first_image_payload(const std::vector<std::byte>& bytes) {
    const auto offsets = test::record_offsets(bytes);
    return static_cast<std::size_t>(offsets.at(2)) + 64;
}

/// The next image or depth record (past stream info and sensors), or nullptr at the end.
const Record* next_image(Reader& reader) {
    const Record* r = reader.next();
    while (r && r->type() != RecordType::Image && r->type() != RecordType::Depth)
        r = reader.next();
    return r;
}

void check_pixels_equal(const Image& got, const cv::Mat& expected) {
    REQUIRE(!got.encoded());
    REQUIRE(got.width == std::uint32_t(expected.cols));
    REQUIRE(got.height == std::uint32_t(expected.rows));
    const std::size_t row = expected.cols * expected.elemSize();
    bool same = true;
    for (int y = 0; y < expected.rows; ++y)
        same = same && std::memcmp(got.data + std::size_t(got.stride) * y, expected.ptr(y), row) == 0;
    CHECK(same);
}

} // namespace

TEST_CASE("PNG and JPEG headers are read without decoding, as encoded") {
    struct Case {
        int type;
        const char* ext;
        ImageEncoding encoding;
        int bit_depth, channels;
    };
    for (const Case c :
         {Case{CV_8UC1, ".png", ImageEncoding::Png, 8, 1}, Case{CV_8UC3, ".png", ImageEncoding::Png, 8, 3},
          Case{CV_16UC1, ".png", ImageEncoding::Png, 16, 1}, Case{CV_8UC1, ".jpg", ImageEncoding::Jpeg, 8, 1},
          Case{CV_8UC3, ".jpg", ImageEncoding::Jpeg, 8, 3}}) {
        CAPTURE(c.ext);
        CAPTURE(c.channels);
        const auto file = file_of(pattern(37, 21, c.type), c.ext);
        CHECK(sniff_encoding(file) == c.encoding);
        const EncodedHeader h = read_encoded_header(file);
        CHECK(h.encoding == c.encoding);
        CHECK(h.width == 37);
        CHECK(h.height == 21);
        CHECK(h.bit_depth == c.bit_depth);
        CHECK(h.channels == c.channels);
    }
    const std::vector<std::byte> text(40, std::byte{'a'});
    CHECK(sniff_encoding(text) == ImageEncoding::Raw);
    CHECK_THROWS_AS(read_encoded_header(text), std::invalid_argument);
    auto png = file_of(pattern(8, 8, CV_8UC1), ".png");
    png.resize(20); // cut inside IHDR
    CHECK_THROWS_WITH_AS(read_encoded_header(png), doctest::Contains("shorter than its header"),
                         std::invalid_argument);
    auto jpeg = file_of(pattern(8, 8, CV_8UC1), ".jpg");
    jpeg.resize(6); // cut inside the first marker segment
    CHECK_THROWS_AS(read_encoded_header(jpeg), std::invalid_argument);
}

TEST_CASE("encoded images read back on both paths, and their pixels are the encoded ones") {
    const cv::Mat gray = pattern(64, 48, CV_8UC1), bgr = pattern(64, 48, CV_8UC3),
                  depth = pattern(64, 48, CV_16UC1);
    const auto gray_png = file_of(gray, ".png"), bgr_png = file_of(bgr, ".png"),
               gray_jpg = file_of(gray, ".jpg");
    const auto depth_png = file_of(depth, ".png");
    // OpenCV writes colour files from BGR; the record's format rgb8 takes R, G, B from them.
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    const std::vector<Image> images = {
        encoded_view(gray_png, ImageEncoding::Png, 64, 48, PixelFormat::Mono8),
        encoded_view(bgr_png, ImageEncoding::Png, 64, 48, PixelFormat::Rgb8),
        encoded_view(gray_jpg, ImageEncoding::Jpeg, 64, 48, PixelFormat::Mono8)};
    const auto bytes = stream_of(images);
    const auto depth_bytes = stream_of(
        {encoded_view(depth_png, ImageEncoding::Png, 64, 48, PixelFormat::Depth16)}, RecordType::Depth);
    for (const test::ReadPath path : test::kReadPaths) {
        CAPTURE(test::name(path));
        test::with_reader(bytes, path, [&](Reader& reader) {
            PixelBuffer buffer;
            const Record* r = next_image(reader);
            REQUIRE(r);
            const Image view = decode<Image>(*r);
            CHECK(view.encoding == ImageEncoding::Png);
            CHECK(view.stride == 0);
            CHECK(view.encoded_size == gray_png.size());
            CHECK(std::memcmp(view.data, gray_png.data(), gray_png.size()) == 0); // the file as it was
            check_pixels_equal(pixels(*r, buffer), gray);
            r = next_image(reader);
            REQUIRE(r);
            check_pixels_equal(pixels(*r, buffer), rgb);
            r = next_image(reader);
            REQUIRE(r);
            CHECK(decode<Image>(*r).encoding == ImageEncoding::Jpeg);
            const Image lossy = pixels(*r, buffer);
            REQUIRE(lossy.width == 64);
            REQUIRE(lossy.height == 48);
            double error = 0; // JPEG at OpenCV's default quality 95: within a few grey levels on average
            for (int y = 0; y < 48; ++y)
                for (int x = 0; x < 64; ++x)
                    error +=
                        std::abs(int(lossy.data[y * lossy.stride + x]) - int(gray.at<std::uint8_t>(y, x)));
            CHECK(error / (64 * 48) < 4.0);
            CHECK(next_image(reader) == nullptr);
            CHECK(reader.complete());
        });
        test::with_reader(depth_bytes, path, [&](Reader& reader) {
            PixelBuffer buffer;
            const Record* r = next_image(reader);
            REQUIRE(r);
            const Image raw = pixels(*r, buffer);
            CHECK(raw.format == PixelFormat::Depth16);
            CHECK(raw.stride == 64 * 2);
            check_pixels_equal(raw, depth);
        });
    }
}

TEST_CASE("RawRecords hands algorithms a raw record of the decoded pixels, other records as they are") {
    const cv::Mat gray = pattern(30, 20, CV_8UC1);
    const auto png = file_of(gray, ".png");
    const cv::Mat raw_pixels = pattern(30, 20, CV_8UC1);
    Image raw{30, 20, 30, PixelFormat::Mono8, 0, raw_pixels.data};
    const auto bytes = stream_of({encoded_view(png, ImageEncoding::Png, 30, 20, PixelFormat::Mono8), raw});
    test::with_reader(bytes, test::ReadPath::Mapped, [&](Reader& reader) {
        RawRecords to_raw;
        const Record* r = next_image(reader);
        const Record& decoded = to_raw(*r);
        CHECK(&decoded != r);
        CHECK(decoded.header.frame_id == 0);
        CHECK(decoded.header.payload_size == 64 + 30 * 20);
        CHECK((decoded.header.flags & kFlagPayloadCrc) == 0);
        check_pixels_equal(decode<Image>(decoded), gray);
        r = next_image(reader);
        CHECK(&to_raw(*r) == r);
    });
}

TEST_CASE("a 1.0 reader refuses an encoded image, and so do bad encoded payloads") {
    const cv::Mat gray = pattern(40, 30, CV_8UC1);
    const auto png = file_of(gray, ".png");
    const auto good = stream_of({encoded_view(png, ImageEncoding::Png, 40, 30, PixelFormat::Mono8)});
    const std::size_t payload = first_image_payload(good);
    // Decodes the first image record of `bytes` on both reader paths; returns the StreamError's message
    // ("" when none; the same on both paths). Its payload CRC is not checked: the sub-header is the test.
    const auto first_image = [](const std::vector<std::byte>& bytes, bool want_pixels) {
        std::string errors[2];
        for (const test::ReadPath path : test::kReadPaths)
            test::with_reader(bytes, path, [&](Reader& reader) {
                PixelBuffer buffer;
                const Record* r = next_image(reader);
                REQUIRE(r);
                try {
                    if (want_pixels)
                        (void)pixels(*r, buffer);
                    else
                        (void)decode<Image>(*r);
                } catch (const StreamError& e) {
                    errors[path == test::ReadPath::Pipe] = e.what();
                }
            });
        CHECK(errors[0] == errors[1]);
        return errors[0];
    };
    const auto refused = [&](const std::vector<std::byte>& bytes, bool want_pixels, const std::string& why) {
        const std::string error = first_image(bytes, want_pixels);
        CHECK_MESSAGE(error.find(why) != std::string::npos, error);
    };
    const auto with_u32 = [&](std::size_t at, std::uint32_t value) {
        auto bytes = good;
        std::memcpy(bytes.data() + payload + at, &value, 4);
        return bytes;
    };

    // The encoding field (sub-header byte 24) was reserved in 1.0, which reads it as raw: stride 0 is then
    // less than a row, a refusal (exit 3), never a misreading of PNG bytes as pixels.
    refused(with_u32(24, 0), false, "image stride 0 is less than a row of 40 bytes");
    refused(with_u32(24, 3), false, "unknown encoding 3");
    refused(with_u32(24, 2), false, "JPEG image payload does not begin with a JPEG signature");
    refused(with_u32(8, 40), false, "stride 40, expected 0");
    refused(with_u32(0, 41), false, "PNG payload is 40x30, its sub-header says 41x30");
    // A PNG claiming 70000 x 70000 gray pixels (4.9 GB) in its IHDR and sub-header alike: refused unread.
    auto huge = with_u32(0, 70000); // the sub-header's width
    const std::uint32_t tall = 70000;
    std::memcpy(huge.data() + payload + 4, &tall, 4);       // and height
    const unsigned char side[4] = {0x00, 0x01, 0x11, 0x70}; // 70000 big-endian: IHDR's width and height
    std::memcpy(huge.data() + payload + 64 + 16, side, 4);
    std::memcpy(huge.data() + payload + 64 + 20, side, 4);
    refused(huge, false, "decodes to 4900000000 bytes, above the payload cap");

    // A corrupt PNG payload: the header agrees, the compressed data do not decode.
    auto corrupt = good;
    for (std::size_t i = payload + 64 + 60; i < payload + 64 + png.size() - 20; ++i)
        corrupt[i] ^= std::byte{0x5A};
    CHECK(first_image(corrupt, false).empty());
    refused(corrupt, true, "PNG image payload cannot be decoded");
}
