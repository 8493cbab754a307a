// Image files kept encoded (ConvertContext::keep_encoded, slam-convert --keep-encoded) on the real TUM
// RGB-D and KITTI slices: every image record holds its PNG file's bytes, its pixels (stream::pixels) are
// those of the same frame converted raw and those OpenCV's Python binding reads from the file
// (reference_pixels.py), and the stream is no larger than the image files it holds plus its framing.
#include "datasets/readers/kitti/kitti.hpp"
#include "datasets/readers/tum/tum.hpp"
#include "helpers.hpp"
#include "stream/pixels.hpp"
#include "stream/sha256.hpp"
#include "stream/writer.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <filesystem>
#include <sstream>
#include <unistd.h>

using namespace slamfuse;
using stream::RecordType;
namespace fs = std::filesystem;

namespace {

using Reader = std::function<datasets::ConvertReport(datasets::ConvertContext&)>;

/// Converts into a file; returns its path.
std::string convert_to(const std::string& name, const Reader& reader, bool keep_encoded) {
    const std::string path = test::temp_dir() + "/" + name;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(fd >= 0);
    {
        stream::Writer writer(fd);
        datasets::ConvertContext context{writer, stream::Provenance{"test", "0", {}, ""}, {}, keep_encoded};
        reader(context);
        writer.finish();
    }
    ::close(fd);
    return path;
}

struct Reference {
    std::uint32_t width = 0, height = 0;
    std::string sha256;
    std::uint64_t file_bytes = 0;
};

/// reference_pixels.py MODE on `files`, a line each.
std::vector<Reference> reference(const std::string& mode, const std::vector<std::string>& files) {
    std::string cmd = "/usr/bin/python3 " SLAMFUSE_TEST_SCRIPTS "/reference_pixels.py " + mode;
    for (const std::string& f : files)
        cmd += " " + f;
    const auto run = test::sh(cmd);
    REQUIRE_MESSAGE(run.exit_code == 0, run.err);
    std::vector<Reference> out;
    std::istringstream lines(run.out);
    for (Reference r; lines >> r.width >> r.height >> r.sha256 >> r.file_bytes;)
        out.push_back(r);
    REQUIRE(out.size() == files.size());
    return out;
}

std::string sha256_of(const stream::Image& image) {
    const std::size_t row = std::size_t{image.width} * stream::bytes_per_pixel(image.format);
    REQUIRE(image.stride == row); // packed rows, as the reference hashes them
    return stream::sha256_hex(image.data, row * image.height);
}

/// Reads the encoded and the raw stream in step: the same records, the encoded images PNG with the
/// raw ones' pixels; checks each image sensor's records against `expected` (in frame order). Returns the
/// bytes of PNG payload (without sub-headers).
std::uint64_t compare(const std::string& encoded, const std::string& raw,
                      std::map<std::uint16_t, std::vector<Reference>> expected) {
    const int fe = ::open(encoded.c_str(), O_RDONLY), fr = ::open(raw.c_str(), O_RDONLY);
    REQUIRE(fe >= 0);
    REQUIRE(fr >= 0);
    std::uint64_t png_bytes = 0;
    std::map<std::uint16_t, std::size_t> seen;
    {
        stream::Reader re(fe), rr(fr);
        stream::PixelBuffer buffer;
        while (const stream::Record* e = re.next()) {
            const stream::Record* r = rr.next();
            REQUIRE(r);
            REQUIRE(e->header.type == r->header.type);
            CHECK(e->header.frame_id == r->header.frame_id);
            CHECK(e->header.stamp_ns == r->header.stamp_ns);
            if (e->type() != RecordType::Image && e->type() != RecordType::Depth) {
                if (e->type() != RecordType::Provenance && e->type() != RecordType::StreamInfo)
                    CHECK(std::equal(e->payload.begin(), e->payload.end(), r->payload.begin(),
                                     r->payload.end()));
                continue;
            }
            const stream::Image view = stream::decode<stream::Image>(*e);
            REQUIRE(view.encoding == stream::ImageEncoding::Png);
            png_bytes += view.encoded_size;
            const stream::Image raw_image = stream::decode<stream::Image>(*r);
            CHECK(view.width == raw_image.width);
            CHECK(view.format == raw_image.format);
            CHECK(view.depth_scale == raw_image.depth_scale);
            const std::string got = sha256_of(stream::pixels(view, buffer, e->offset));
            CHECK(got == sha256_of(raw_image));
            const auto& refs = expected.at(e->header.sensor_id);
            const std::size_t i = seen[e->header.sensor_id]++;
            REQUIRE(i < refs.size());
            CHECK(view.width == refs[i].width);
            CHECK(view.height == refs[i].height);
            CHECK(view.encoded_size == refs[i].file_bytes);
            CHECK(got == refs[i].sha256);
        }
        CHECK(rr.next() == nullptr);
        CHECK(re.complete());
        for (const auto& [sensor, refs] : expected)
            CHECK(seen[sensor] == refs.size());
    }
    ::close(fe);
    ::close(fr);
    return png_bytes;
}

std::vector<std::string> pngs(const std::string& dir) {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".png") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

/// The encoded stream holds the image files as they are (`png_bytes`, its PNG payloads, are their bytes)
/// and is no larger than they are plus its framing: 64-byte headers and sub-headers and padding (under 192
/// bytes a record) and the pose and IMU records, within 1% of the files.
void check_size(const std::string& what, const std::string& encoded, const std::string& raw,
                std::uint64_t png_bytes, const std::vector<std::vector<std::string>>& lists) {
    std::uint64_t files = 0;
    for (const auto& list : lists)
        for (const std::string& f : list)
            files += fs::file_size(f);
    CHECK(png_bytes == files);
    const auto size = fs::file_size(encoded);
    MESSAGE(what << ": PNG files " << files << " bytes, encoded stream " << size << ", raw stream "
                 << fs::file_size(raw));
    CHECK(size > files);
    CHECK(size < files * 1.01);
}

} // namespace

TEST_CASE("keep-encoded: KITTI raw gray stereo, pixels as raw and as cv2.imread, no larger than the PNGs") {
    const std::string dir = test::data_dir("/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync");
    datasets::KittiOptions o = test::kitti_options(dir);
    o.lidar = false;
    const Reader reader = [&](auto& ctx) { return datasets::convert_kitti(o, ctx); };
    const std::string encoded = convert_to("kitti-encoded.slf", reader, true);
    const std::string raw = convert_to("kitti-raw.slf", reader, false);
    const auto left = pngs(dir + "/image_00/data"), right = pngs(dir + "/image_01/data");
    REQUIRE(left.size() == 40);
    const std::uint64_t png_bytes =
        compare(encoded, raw, {{0, reference("gray", left)}, {1, reference("gray", right)}});
    check_size("KITTI", encoded, raw, png_bytes, {left, right});
    CHECK(fs::file_size(raw) > 1.5 * fs::file_size(encoded)); // raw gray pixels: 1.65x these PNGs
}

TEST_CASE("keep-encoded: TUM fr3/teddy RGB and 16-bit depth, pixels as raw and as cv2.imread") {
    const std::string dir = test::data_dir("/tum/rgbd_dataset_freiburg3_teddy");
    const Reader reader = [&](auto& ctx) { return datasets::convert_tum(test::tum_options(dir), ctx); };
    const std::string encoded = convert_to("tum-encoded.slf", reader, true);
    const std::string raw = convert_to("tum-raw.slf", reader, false);
    // The frames' files: the pairs of associate.py's rule (tests/datasets/associate.py), named by stamp.
    const auto py =
        test::sh("python3 " SLAMFUSE_TEST_SCRIPTS "/associate.py " + dir + "/rgb.txt " + dir + "/depth.txt");
    REQUIRE(py.exit_code == 0);
    std::vector<std::string> rgb, depth;
    std::istringstream lines(py.out);
    for (std::string a, b; lines >> a >> b;) {
        rgb.push_back(dir + "/rgb/" + a + ".png");
        depth.push_back(dir + "/depth/" + b + ".png");
    }
    REQUIRE(rgb.size() == 157);
    const std::uint64_t png_bytes =
        compare(encoded, raw, {{0, reference("rgb", rgb)}, {1, reference("depth16", depth)}});
    check_size("TUM", encoded, raw, png_bytes, {rgb, depth});
    CHECK(fs::file_size(raw) > 2 * fs::file_size(encoded));
}
