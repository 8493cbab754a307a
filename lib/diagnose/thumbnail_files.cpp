// The thumbnails of each window: the frames at and around its top frame of interest.
#include "diagnose/report.hpp"
#include "plot/gnuplot.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace slamfuse::diagnose {

namespace {

std::string caption(const RunData& run, std::uint64_t frame) {
    std::string s = "frame " + std::to_string(frame);
    for (const FrameData& f : run.frames) {
        if (f.frame != frame) continue;
        char buf[96];
        if (std::isfinite(f.ape)) {
            std::snprintf(buf, sizeof buf, ", APE %.3g m", f.ape);
            s += buf;
        }
        if (const auto it = f.inputs.find("brightness"); it != f.inputs.end()) {
            std::snprintf(buf, sizeof buf, ", brightness %.1f", it->second);
            s += buf;
        }
        if (!f.perturbation.empty()) s += ", " + f.perturbation;
    }
    return s;
}

/// The `around` frames before and after `centre` among the keys of `frames`, and `centre` (or its nearest).
template <class Map>
std::vector<std::uint64_t> around(const Map& frames, std::uint64_t centre, std::size_t n) {
    std::vector<std::uint64_t> out;
    if (frames.empty()) return out;
    auto it = frames.lower_bound(centre);
    if (it == frames.end()) --it;
    auto lo = it;
    for (std::size_t k = 0; k < n && lo != frames.begin(); ++k)
        --lo;
    auto hi = it;
    for (std::size_t k = 0; k < n && std::next(hi) != frames.end(); ++k)
        ++hi;
    for (auto i = lo;; ++i) {
        out.push_back(i->first);
        if (i == hi) break;
    }
    return out;
}

} // namespace

std::vector<ThumbFile> write_thumbnails(const std::string& dir, const RunData& run, const Diagnosis& d,
                                        const OutputConfig& o) {
    std::vector<ThumbFile> out;
    if (run.thumbnails.empty() && run.scans.empty()) return out;
    if (!d.windows.empty()) std::filesystem::create_directories(dir + "/thumbs");
    for (std::size_t wi = 0; wi < d.windows.size() && wi < o.thumb_windows; ++wi) {
        const Window& w = d.windows[wi];
        const std::uint64_t centre = w.frames.front().frame;
        for (std::uint64_t f : around(run.thumbnails, centre, o.thumbs_around)) {
            const std::string rel = "thumbs/frame_" + std::to_string(f) + ".jpg";
            const auto& jpeg = run.thumbnails.at(f).jpeg;
            std::ofstream(dir + "/" + rel, std::ios::binary)
                .write(reinterpret_cast<const char*>(jpeg.data()), static_cast<std::streamsize>(jpeg.size()));
            out.push_back({wi, f, rel, run.thumbnails.at(f).sensor + " " + caption(run, f), f == centre});
        }
        for (std::uint64_t f : around(run.scans, centre, o.thumbs_around)) {
            const std::string rel = "thumbs/scan_" + std::to_string(f) + ".png";
            const std::string data = dir + "/thumbs/scan_" + std::to_string(f) + ".dat";
            {
                std::ofstream pts(data);
                const auto& xy = run.scans.at(f).xy;
                for (std::size_t i = 0; i + 1 < xy.size(); i += 2)
                    pts << xy[i] << ' ' << xy[i + 1] << '\n';
            }
            const std::string title = run.scans.at(f).sensor + " frame " + std::to_string(f) + " (" +
                                      std::to_string(run.scans.at(f).xy.size() / 2) + " points shown)";
            plot::run_gnuplot(o.gnuplot, data + ".gp", scan_plot_script(dir + "/" + rel, data, title));
            std::filesystem::remove(data);
            std::filesystem::remove(data + ".gp");
            out.push_back(
                {wi, f, rel, run.scans.at(f).sensor + " top view, " + caption(run, f), f == centre});
        }
    }
    return out;
}

} // namespace slamfuse::diagnose
