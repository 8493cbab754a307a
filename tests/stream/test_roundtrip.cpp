// One generic round trip applied to every record type, through both reader paths.
#include "read_paths.hpp"
#include "stream/error.hpp"
#include "stream/writer.hpp"

#include <cstring>
#include <doctest/doctest.h>

using namespace slamfuse;
using namespace slamfuse::stream;
using slamfuse::test::ReadPath;

namespace {

constexpr RecordMeta kMeta{0, 42, 1'234'567'890'123'456'789LL};

// Each case: the record type, how to write a sample, and how to check the decoded record.
struct StreamInfoCase {
    static StreamInfo value() { return {"kitti", "2011_09_26_drive_0013_sync", "/data/kitti", {{"a", "b"}}}; }
    static void write(Writer& w) { w.write(value()); }
    static void check(const Record& r) { CHECK(decode<StreamInfo>(r) == value()); }
    static constexpr RecordType type = RecordType::StreamInfo;
};

struct SensorInfoCase {
    static SensorInfo value() {
        SensorInfo s;
        s.id = 7;
        s.kind = SensorKind::StereoPair;
        s.name = "stereo";
        s.rate_hz = 20;
        s.T_body_sensor = {{0.1, -0.2, 0.3}, {0.5, 0.5, 0.5, 0.5}};
        s.width = 752;
        s.height = 480;
        s.format = PixelFormat::Mono8;
        s.camera_model = "pinhole";
        s.intrinsics = {458.654, 457.296, 367.215, 248.375};
        s.distortion_model = "radtan";
        s.distortion = {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05};
        s.members = {0, 1};
        s.beams = 64;
        s.fov_up_deg = 2;
        s.fov_down_deg = -24.9;
        s.min_range = 0.5;
        s.max_range = 120;
        s.gyro_noise = 1.6968e-04;
        s.accel_random_walk = 3.0e-3;
        s.reference = "cam0";
        s.algorithm = "orb";
        s.extra = {{"serial", "123"}};
        return s;
    }
    static void write(Writer& w) { w.write(value()); }
    static void check(const Record& r) {
        CHECK(r.header.sensor_id == 7);
        CHECK(decode<SensorInfo>(r) == value());
    }
    static constexpr RecordType type = RecordType::SensorInfo;
};

struct ProvenanceCase {
    static Provenance value() { return {"slam-fuzz", "0.1.0", {"-c", "blur.json"}, "2026-12-13T04:00:00Z"}; }
    static void write(Writer& w) { w.write(value()); }
    static void check(const Record& r) { CHECK(decode<Provenance>(r) == value()); }
    static constexpr RecordType type = RecordType::Provenance;
};

struct PerturbationCase {
    static Perturbation value() { return {"rule-1", "blur", {{"k", 5}, {"sigma", 0.5}}}; }
    static void write(Writer& w) { w.write(kMeta, value()); }
    static void check(const Record& r) {
        CHECK(r.header.frame_id == kMeta.frame_id);
        CHECK(decode<Perturbation>(r) == value());
    }
    static constexpr RecordType type = RecordType::Perturbation;
};

struct EventCase {
    static Event value() { return {EventKind::TrackingLost, "too few inliers: 3 < 15"}; }
    static void write(Writer& w) { w.write(kMeta, value()); }
    static void check(const Record& r) { CHECK(decode<Event>(r) == value()); }
    static constexpr RecordType type = RecordType::Event;
};

struct MetricCase {
    static Metric value() { return {{{"ape", 0.125}, {"brightness", 101.5}, {"alpha", -3}}}; }
    static void write(Writer& w) { w.write(kMeta, value()); }
    static void check(const Record& r) { CHECK(decode<Metric>(r) == value()); } // order is kept
    static constexpr RecordType type = RecordType::Metric;
};

struct TimingCase {
    static Timing value() { return {12'345'678, 11'000'000, 250'000, 512ll << 20}; }
    static void write(Writer& w) { w.write(kMeta, value()); }
    static void check(const Record& r) { CHECK(decode<Timing>(r) == value()); }
    static constexpr RecordType type = RecordType::Timing;
};

template <RecordType Type, PixelFormat Format> struct ImageCase {
    static constexpr std::uint32_t kW = 13, kH = 5, kStride = 13 * 4 + 8; // rows padded beyond the pixels
    static std::vector<std::uint8_t> pixels() {
        std::vector<std::uint8_t> p(kStride * kH);
        for (std::size_t i = 0; i < p.size(); ++i)
            p[i] = static_cast<std::uint8_t>(i * 31 + 7);
        return p;
    }
    static void write(Writer& w) {
        const auto p = pixels();
        w.write(Type, kMeta, encode(Image{kW, kH, kStride, Format, 5000, p.data()}));
    }
    static void check(const Record& r) {
        const Image img = decode<Image>(r);
        CHECK(img.width == kW);
        CHECK(img.height == kH);
        CHECK(img.stride == kStride);
        CHECK(img.format == Format);
        CHECK(img.depth_scale == 5000);
        CHECK(img.data == reinterpret_cast<const std::uint8_t*>(r.payload.data()) + 64); // a view, not a copy
        const auto p = pixels();
        CHECK(std::memcmp(img.data, p.data(), p.size()) == 0);
    }
    static constexpr RecordType type = Type;
};

struct PointCloudCase {
    static std::vector<Point> points() {
        std::vector<Point> pts;
        for (int i = 0; i < 1000; ++i)
            pts.push_back({0.5f * i, -0.25f * i, 1.0f + i, 0.01f * i, 1e-5f * i,
                           static_cast<std::uint16_t>(i % 64), 0});
        return pts;
    }
    static void write(Writer& w) {
        const auto pts = points();
        w.write(kMeta, PointCloud{pts});
    }
    static void check(const Record& r) {
        const auto cloud = decode<PointCloud>(r);
        const auto pts = points();
        REQUIRE(cloud.points.size() == pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i)
            CHECK(cloud.points[i] == pts[i]);
    }
    static constexpr RecordType type = RecordType::PointCloud;
};

struct ImuCase {
    static std::vector<ImuSample> samples() {
        std::vector<ImuSample> s;
        for (int i = 0; i < 10; ++i)
            s.push_back({1000 + 5'000'000ll * i, {0.1 * i, 0.2, -0.3}, {0.0, 0.0, 9.81 + i}});
        return s;
    }
    static void write(Writer& w) {
        const auto s = samples();
        w.write(kMeta, ImuBatch{s});
    }
    static void check(const Record& r) {
        const auto batch = decode<ImuBatch>(r);
        const auto s = samples();
        REQUIRE(batch.samples.size() == s.size());
        for (std::size_t i = 0; i < s.size(); ++i)
            CHECK(batch.samples[i] == s[i]);
    }
    static constexpr RecordType type = RecordType::Imu;
};

template <RecordType Type, std::uint32_t Flags> struct PoseCase {
    static PoseRecord value() {
        return {{{1.5, -2.25, 1e6 + 0.125}, {0.1, 0.2, 0.3, 0.927361849549570}}, Flags};
    }
    static void write(Writer& w) { w.write(Type, kMeta, encode(value())); }
    static void check(const Record& r) { CHECK(decode<PoseRecord>(r) == value()); }
    static constexpr RecordType type = Type;
};

template <class Case> std::vector<std::byte> stream_with() {
    const std::string file = test::temp_dir() + "/case.slf";
    {
        std::FILE* f = std::fopen(file.c_str(), "wb");
        REQUIRE(f);
        {
            Writer w(::fileno(f));
            const bool info_case = Case::type == RecordType::StreamInfo;
            if (info_case)
                Case::write(w);
            else
                w.write(StreamInfo{"test", "roundtrip", "", {}});
            SensorInfo cam;
            cam.id = 0;
            cam.name = "cam0";
            w.write(cam);
            if (!info_case) Case::write(w);
            w.finish();
        }
        std::fclose(f);
    }
    return test::read_file(file);
}

using Mono8Image = ImageCase<RecordType::Image, PixelFormat::Mono8>;
using RgbImage = ImageCase<RecordType::Image, PixelFormat::Rgb8>;
using Depth16Image = ImageCase<RecordType::Depth, PixelFormat::Depth16>;
using Depth32Image = ImageCase<RecordType::Depth, PixelFormat::Depth32F>;
using GroundTruthPose = PoseCase<RecordType::GroundTruthPose, 0>;
using FinalEstimatedPose = PoseCase<RecordType::EstimatedPose, kPoseFinal>;

} // namespace

TEST_CASE_TEMPLATE("every record type survives a round trip through both reader paths", Case, StreamInfoCase,
                   SensorInfoCase, ProvenanceCase, PerturbationCase, EventCase, MetricCase, TimingCase,
                   Mono8Image, RgbImage, Depth16Image, Depth32Image, PointCloudCase, ImuCase, GroundTruthPose,
                   FinalEstimatedPose) {
    const auto bytes = stream_with<Case>();
    for (auto path : test::kReadPaths) {
        CAPTURE(test::name(path));
        test::with_reader(bytes, path, [](Reader& reader) {
            int seen = 0;
            while (const Record* r = reader.next()) {
                if (r->type() != Case::type) continue;
                if (Case::type == RecordType::SensorInfo && r->header.sensor_id != 7) continue;
                ++seen;
                CHECK(r->header.payload_size == r->payload.size());
                Case::check(*r);
            }
            CHECK(seen == 1);
            CHECK(reader.complete());
        });
    }
}

TEST_CASE("decoding a record as the wrong type is an error") {
    const auto bytes = stream_with<TimingCase>();
    test::with_reader(bytes, ReadPath::Mapped, [](Reader& reader) {
        while (const Record* r = reader.next()) {
            if (r->type() != RecordType::Timing) continue;
            CHECK_THROWS_AS(decode<Image>(*r), StreamError);
            CHECK_THROWS_AS(decode<SensorInfo>(*r), StreamError);
            CHECK_THROWS_AS(decode<PoseRecord>(*r), StreamError);
        }
    });
}
