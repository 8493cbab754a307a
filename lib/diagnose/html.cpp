// report.html: one page with every image embedded (data: URIs), readable offline.
#include "diagnose/report.hpp"
#include "diagnose/run_numbers.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace slamfuse::diagnose {

namespace {

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
        case '&':
            o += "&amp;";
            break;
        case '<':
            o += "&lt;";
            break;
        case '>':
            o += "&gt;";
            break;
        case '"':
            o += "&quot;";
            break;
        default:
            o += c;
        }
    }
    return o;
}

std::string base64(const std::string& bytes) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = (unsigned(static_cast<unsigned char>(bytes[i])) << 16) |
                           (unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8) |
                           static_cast<unsigned char>(bytes[i + 2]);
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = unsigned(static_cast<unsigned char>(bytes[i])) << 16;
        out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const unsigned v = (unsigned(static_cast<unsigned char>(bytes[i])) << 16) |
                           (unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8);
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
    }
    return out;
}

/// An <img> with the file embedded; a file that cannot be read keeps its relative path (and shows as broken).
std::string img(const std::string& dir, const std::string& rel, const std::string& alt,
                const std::string& cls) {
    std::ifstream in(dir + "/" + rel, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const std::string mime =
        rel.size() > 4 && rel.substr(rel.size() - 4) == ".jpg" ? "image/jpeg" : "image/png";
    const std::string src =
        in && !bytes.str().empty() ? "data:" + mime + ";base64," + base64(bytes.str()) : rel;
    return "<img class=\"" + cls + "\" src=\"" + src + "\" alt=\"" + esc(alt) + "\">";
}

std::string f3(double v, const char* fmt = "%.3g") {
    if (!std::isfinite(v)) return "&ndash;";
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

std::string reason_text(const Reason& r) {
    if (r.kind == "event") return esc(r.detail);
    if (r.kind == "rpe-spike" || r.kind == "jump-spike")
        return r.kind + " " + f3(r.value) + " m (running median " + f3(r.limit) + " m)";
    return r.kind + " " + f3(r.value) + (r.kind == "time" ? " s" : " m") + " &gt; " + f3(r.limit);
}

const char* kStyle = R"(
body{font-family:'DejaVu Sans',Arial,sans-serif;margin:24px auto;max-width:1240px;color:#222;background:#fff}
h1{font-size:24px;margin-bottom:4px}h2{font-size:19px;border-bottom:2px solid #ddd;padding-bottom:3px;margin-top:28px}
h3{font-size:16px;margin-bottom:6px}.meta{color:#555}.warn{background:#fff3cd;border:1px solid #e0c36a;padding:8px 12px;margin:6px 0}
table{border-collapse:collapse;margin:6px 0 12px}td,th{border:1px solid #ccc;padding:3px 8px;font-size:13px;text-align:right}
th{background:#f2f2f2}td.l,th.l{text-align:left}img.plot{max-width:100%;border:1px solid #ddd;margin:6px 0}
.thumbs{display:flex;flex-wrap:wrap;gap:8px}.thumbs figure{margin:0;max-width:260px;font-size:12px}
.thumbs img{max-width:100%;border:2px solid #ccc}.thumbs figure.fail img{border-color:#c0392b}
pre{background:#f6f6f6;padding:8px;overflow-x:auto;font-size:12px;white-space:pre-wrap}.window{border:1px solid #ddd;padding:4px 14px 10px;margin:12px 0}
#broken{display:none;background:#f8d7da;border:1px solid #c0392b;padding:8px}
)";

const char* kImageCheck = R"(<script>
window.addEventListener('load', function () {
  var imgs = document.images, broken = 0;
  for (var i = 0; i < imgs.length; ++i) if (!imgs[i].complete || imgs[i].naturalWidth === 0) ++broken;
  document.body.setAttribute('data-images', String(imgs.length));
  document.body.setAttribute('data-images-broken', String(broken));
  if (broken > 0) {
    var b = document.getElementById('broken');
    b.textContent = broken + ' of ' + imgs.length + ' images could not be shown.';
    b.style.display = 'block';
  }
});
</script>)";

/// The run's headline numbers as one table row; a value the run cannot give is a dash with the reason.
std::string numbers_table(const RunNumbers& n) {
    auto cell = [](const std::string& value, const std::string& why_missing) {
        return value == "&ndash;" ? "<td title=\"" + esc(why_missing) + "\">&ndash;</td>"
                                  : "<td>" + value + "</td>";
    };
    std::ostringstream h;
    h << "<table id=\"numbers\"><tr><th>APE RMSE (m)</th><th>RPE RMSE (m)</th><th>KITTI t_err (%)</th>"
      << "<th>KITTI r_err (deg/100 m)</th><th>fps</th><th>mean compute (ms)</th><th>peak memory (MiB)</th>"
      << "<th>tracking lost</th></tr>\n<tr>"
      << cell(f3(n.ape_rmse_m, "%.4g"), "no APE: no ground truth or no metric records")
      << cell(f3(n.rpe_rmse_m, "%.4g"), "no RPE: no ground truth or no metric records")
      << cell(n.kitti ? f3(n.kitti->t_err_pct, "%.3g") : "&ndash;",
              "KITTI errors need 100 m of ground-truth path with orientations")
      << cell(n.kitti ? f3(n.kitti->r_err_deg_per_100m, "%.3g") : "&ndash;",
              "KITTI errors need 100 m of ground-truth path with orientations")
      << cell(f3(n.timing.fps, "%.4g"), "no compute times")
      << cell(f3(n.timing.mean_ms, "%.4g"), "no compute times")
      << cell(n.peak_rss_mb ? f3(*n.peak_rss_mb, "%.4g") : "&ndash;", "no memory in slam-run's timings")
      << "<td>" << n.lost_events << "</td></tr>\n</table>\n<p class=\"meta\">APE over " << n.ape_frames
      << " frames, RPE over " << n.rpe_frames << " frames (slam-eval's per-frame values)";
    if (std::isfinite(n.path_m)) h << ", ground-truth path " << f3(n.path_m, "%.4g") << " m";
    if (n.kitti) h << ", " << n.kitti->segments << " KITTI segment" << (n.kitti->segments == 1 ? "" : "s");
    h << ".</p>\n";
    return h.str();
}

} // namespace

std::string report_html(const std::string& dir, const RunData& run, const Diagnosis& d, const Written& w) {
    std::ostringstream h;
    h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>slam-diagnose: "
      << esc(run.dataset + " " + run.sequence) << "</title>\n<style>" << kStyle
      << "</style></head>\n<body>\n";
    h << "<h1>slam-diagnose report</h1>\n<p class=\"meta\">dataset <b>"
      << esc(run.dataset.empty() ? "?" : run.dataset) << "</b>, sequence <b>"
      << esc(run.sequence.empty() ? "?" : run.sequence) << "</b>, algorithm <b>"
      << esc(run.algorithm.empty() ? "?" : run.algorithm) << "</b>, input: " << esc(run.source) << ", "
      << run.frames.size() << " frames";
    if (!run.frames.empty())
        h << " (" << run.frames.front().frame << "&ndash;" << run.frames.back().frame << ")";
    h << "</p>\n<div id=\"broken\"></div>\n" << numbers_table(run_numbers(run));
    for (const auto& msg : run.warnings)
        h << "<div class=\"warn\">" << esc(msg) << "</div>\n";
    for (const auto& msg : w.warnings)
        h << "<div class=\"warn\">" << esc(msg) << "</div>\n";

    h << "<h2>Summary</h2>\n<p>" << d.frames.size() << " frames of interest in " << d.windows.size()
      << " window(s); " << run.events.size() << " event(s).";
    h << "</p>\n";
    if (!d.headline.empty()) h << "<p id=\"headline\"><b>" << esc(d.headline) << "</b></p>\n";
    if (!d.correlation_headline.empty())
        h << "<p id=\"correlation-headline\" class=\"meta\">Beside it, " << esc(d.correlation_headline)
          << ".</p>\n";
    for (const Plot& p : w.plots)
        h << "<h3>" << esc(p.title) << "</h3>\n"
          << img(dir, "plots/" + p.name + ".png", p.title, "plot") << "\n<p class=\"meta\">SVG: plots/"
          << esc(p.name) << ".svg</p>\n";

    if (!d.correlations.empty()) {
        h << "<h2>Correlation of the error with each metric</h2>\n<table><tr><th class=\"l\">error</th><th "
             "class=\"l\">metric</th>"
          << "<th>Pearson (lag 0)</th><th>Spearman (lag 0)</th><th>best "
             "lag</th><th>Pearson</th><th>Spearman</th><th>n</th></tr>\n";
        for (const MetricCorrelation& c : d.correlations) {
            LaggedCorrelation zero{};
            for (const auto& l : c.lags)
                if (l.lag == 0) zero = l;
            h << "<tr><td class=\"l\">" << c.error << "</td><td class=\"l\">" << esc(c.metric) << "</td><td>"
              << f3(zero.pearson, "%.3f") << "</td><td>" << f3(zero.spearman, "%.3f") << "</td><td>"
              << c.best.lag << "</td><td>" << f3(c.best.pearson, "%.3f") << "</td><td>"
              << f3(c.best.spearman, "%.3f") << "</td><td>" << c.best.n << "</td></tr>\n";
        }
        h << "</table>\n<p class=\"meta\">Lag L pairs the error of frame i with the metric of frame "
             "i&minus;L "
          << "(positive: the metric leads).</p>\n";
    }

    h << "<h2>Windows of interest</h2>\n";
    if (d.windows.empty())
        h << "<p>None: no frame met a threshold, spiked, or carried a failure event.</p>\n";
    for (std::size_t i = 0; i < d.windows.size(); ++i) {
        const Window& x = d.windows[i];
        h << "<div class=\"window\"><h3>#" << i + 1 << ": frames " << x.first << "&ndash;" << x.last
          << " (score " << f3(x.score) << ", peak error " << f3(x.peak_error) << " m";
        if (x.peak_frame) h << " at frame " << *x.peak_frame;
        h << ")</h3>\n<ul>\n";
        for (std::size_t k = 0; k < x.frames.size() && k < 5; ++k) {
            h << "<li>frame " << x.frames[k].frame << ": ";
            for (std::size_t r = 0; r < x.frames[k].reasons.size(); ++r)
                h << (r ? "; " : "") << reason_text(x.frames[k].reasons[r]);
            h << "</li>\n";
        }
        if (x.frames.size() > 5) h << "<li>and " << x.frames.size() - 5 << " more</li>\n";
        for (const EventData& e : x.events)
            h << "<li>event at frame " << e.frame << ": " << esc(e.kind)
              << (e.message.empty() ? "" : " (" + esc(e.message) + ")") << "</li>\n";
        for (const std::string& p : x.perturbations)
            h << "<li>perturbation applied: " << esc(p) << "</li>\n";
        h << "</ul>\n<p><b>" << esc(x.headline) << "</b></p>\n";
        if (!x.causes.empty()) {
            h << "<ol class=\"causes\">\n";
            for (const Cause& c : x.causes)
                h << "<li>" << esc(c.text) << "</li>\n";
            h << "</ol>\n";
        }
        if (!x.changes.empty()) {
            h << "<table><tr><th class=\"l\">metric</th><th>baseline mean</th><th>baseline "
                 "std</th><th>before</th><th>during</th>"
              << "<th>change</th><th>relative</th><th>z</th><th>onset before</th><th>onset after</th>"
              << "<th>onset z</th><th>moved at</th></tr>\n";
            for (const MetricChange& m : x.changes)
                h << "<tr><td class=\"l\">" << esc(m.metric) << "</td><td>" << f3(m.baseline_mean)
                  << "</td><td>" << f3(m.baseline_std) << "</td><td>" << f3(m.before_mean) << "</td><td>"
                  << f3(m.during_mean) << "</td><td>" << f3(m.change) << "</td><td>"
                  << (std::isfinite(m.relative) ? f3(100 * m.relative, "%.1f") + " %" : f3(m.relative))
                  << "</td><td>" << f3(m.z, "%.2f") << "</td><td>" << f3(m.onset_before_mean) << "</td><td>"
                  << f3(m.onset_after_mean) << "</td><td>" << f3(m.onset_z, "%.2f") << "</td><td>"
                  << (m.moved ? std::to_string(static_cast<long long>(x.onset) + *m.moved) : "&ndash;")
                  << "</td></tr>\n";
            h << "</table>\n";
        }
        h << "<p>Replay this window:</p><pre>" << esc(x.pipeline) << "</pre>\n";
        bool any = false;
        for (const ThumbFile& t : w.thumbs) {
            if (t.window != i) continue;
            if (!any) h << "<div class=\"thumbs\">\n";
            any = true;
            h << "<figure" << (t.failure_point ? " class=\"fail\"" : "") << ">"
              << img(dir, t.path, t.caption, "thumb") << "<figcaption>" << esc(t.caption)
              << (t.failure_point ? " <b>(failure point)</b>" : "") << "</figcaption></figure>\n";
        }
        if (any) h << "</div>\n";
        h << "</div>\n";
    }
    if (!run.events.empty()) {
        h << "<h2>Events</h2>\n<table><tr><th>frame</th><th class=\"l\">kind</th><th "
             "class=\"l\">message</th></tr>\n";
        for (const EventData& e : run.events)
            h << "<tr><td>" << e.frame << "</td><td class=\"l\">" << esc(e.kind) << "</td><td class=\"l\">"
              << esc(e.message) << "</td></tr>\n";
        h << "</table>\n";
    }
    h << "<p class=\"meta\">Machine-readable: diagnosis.json (schema slamfuse.diagnose/1).</p>\n"
      << kImageCheck << "\n</body></html>\n";
    return h.str();
}

} // namespace slamfuse::diagnose
