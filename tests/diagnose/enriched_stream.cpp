#include "enriched_stream.hpp"

#include "stream/writer.hpp"

#include <cmath>
#include <fcntl.h>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace slamfuse::test {

using namespace stream;

namespace {
constexpr std::uint32_t kW = 64, kH = 48, kSquare = 16; // a 16x16 square of value 250 (dark: 150)
}

std::vector<KnownFrame> known_frames(const InjectedFailure& s) {
    std::vector<KnownFrame> out;
    double drift = 0;
    for (std::uint32_t f = 0; f < s.frames; ++f) {
        const bool dark = f >= s.dark_first && f <= s.dark_last;
        const bool lost = f >= s.lost_first && f <= s.dark_last;
        const double previous = drift;
        if (lost)
            drift += 0.2;
        else if (f == s.dark_last + 1)
            drift = 0; // relocalised onto the ground truth
        const double bg = dark ? s.dark : s.light, sq = dark ? 150 : 250;
        const double brightness = (bg * (kW * kH - kSquare * kSquare) + sq * kSquare * kSquare) / (kW * kH);
        // A small deterministic wobble so that nothing is constant outside the failure.
        const double wobble = 0.001 * ((f * 7) % 5);
        const double ape = drift + wobble;
        const double rpe = std::abs(drift - previous) + 0.0005 * ((f * 3) % 4);
        out.push_back({f, 0.1 * f, ape, f == 0 ? NAN : rpe, brightness, 400.0 + 5.0 * ((f * 37) % 11),
                       5.0 + (f % 3), dark});
    }
    return out;
}

void write_injected_stream(const std::string& path, const InjectedFailure& s) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw std::runtime_error(path + ": cannot create");
    {
        Writer w(fd);
        w.write(StreamInfo{"synthetic", "injected-failure", "tests/diagnose", {}});
        w.write(Provenance{"slam-convert", "test", {"synthetic", "--frames", std::to_string(s.frames)}, ""});
        w.write(Provenance{"slam-fuzz", "test", {"-c", "dark.json"}, ""});
        w.write(Provenance{"slam-run", "test", {"vo", "--from-frame", "0", "--param", "a b=1"}, ""});
        SensorInfo cam;
        cam.id = 0;
        cam.kind = SensorKind::Camera;
        cam.name = "cam0";
        cam.width = kW;
        cam.height = kH;
        cam.format = PixelFormat::Mono8;
        if (s.images) w.write(cam);
        SensorInfo gt;
        gt.id = 1;
        gt.kind = SensorKind::GroundTruth;
        gt.name = "groundtruth";
        if (s.ground_truth) w.write(gt);
        SensorInfo est;
        est.id = 2;
        est.kind = SensorKind::Estimate;
        est.name = "estimate";
        est.algorithm = "vo";
        w.write(est);
        std::vector<std::uint8_t> pixels(kW * kH);
        double drift = 0;
        for (const KnownFrame& k : known_frames(s)) {
            const std::uint64_t f = k.frame;
            const std::int64_t stamp = static_cast<std::int64_t>(f) * 100'000'000 + 1'000'000'000;
            if (k.dark)
                w.write(RecordMeta{0, f, stamp}, Perturbation{"dark", "brightness", {{"delta", -100}}});
            if (s.images) {
                for (std::uint32_t y = 0; y < kH; ++y)
                    for (std::uint32_t x = 0; x < kW; ++x) {
                        const bool in_square = x >= 24 && x < 24 + kSquare && y >= 16 && y < 16 + kSquare;
                        pixels[y * kW + x] = in_square ? (k.dark ? 150 : 250) : (k.dark ? s.dark : s.light);
                    }
                w.write(RecordType::Image, {0, f, stamp},
                        encode(Image{kW, kH, kW, PixelFormat::Mono8, 0, pixels.data()}));
            }
            // Ground truth: a circle of radius 5 m in the x-y plane; the estimate drifts along +y when lost.
            const double a = 0.05 * static_cast<double>(f);
            const Pose g{{5 * std::cos(a), 5 * std::sin(a), 0.2}, {0, 0, std::sin(a / 2), std::cos(a / 2)}};
            if (s.ground_truth) w.write(RecordType::GroundTruthPose, {1, f, stamp}, encode(PoseRecord{g, 0}));
            drift = k.ape - 0.001 * ((f * 7) % 5);
            Pose e = g;
            e.t[1] += drift;
            w.write(RecordType::EstimatedPose, {2, f, stamp}, encode(PoseRecord{e, 0}));
            w.write(RecordMeta{2, f, stamp}, Timing{static_cast<std::int64_t>(k.compute_ms * 1e6), 0, 0, 0});
            if (f == s.lost_first)
                w.write(RecordMeta{2, f, stamp}, Event{EventKind::TrackingLost, "too few features"});
            if (f == s.dark_last + 1) w.write(RecordMeta{2, f, stamp}, Event{EventKind::Relocalised, ""});
            if (s.metrics) {
                Metric m;
                if (s.ground_truth) {
                    m.values.emplace_back("ape", k.ape);
                    if (std::isfinite(k.rpe)) m.values.emplace_back("rpe", k.rpe);
                }
                if (s.images) m.values.emplace_back("brightness", k.brightness);
                m.values.emplace_back("keypoints", k.keypoints);
                m.values.emplace_back("compute_ms", k.compute_ms);
                w.write(RecordMeta{kNoSensor, f, stamp}, m);
            }
        }
        w.finish();
    }
    ::close(fd);
}

void write_injected_csv(const std::string& path, const InjectedFailure& s) {
    std::ofstream out(path);
    out << "time,frame,ape,rpe,brightness,keypoints,perturbation,compute_ms\n";
    out.precision(12);
    for (const KnownFrame& k : known_frames(s)) {
        out << 1.0 + k.time_s << ',' << k.frame << ',' << k.ape << ',';
        if (std::isfinite(k.rpe)) out << k.rpe;
        out << ',' << k.brightness << ',' << k.keypoints << ',' << (k.dark ? "brightness(delta=-100)" : "")
            << ',' << k.compute_ms << '\n';
    }
}

} // namespace slamfuse::test
