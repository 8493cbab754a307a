// Command lines that replay a window: slam-run's recorded arguments with --from-frame/--max-frames.
#include "diagnose/diagnose.hpp"

namespace slamfuse::diagnose {

namespace {

/// A word as a POSIX shell reads it back: bare when safe, else in single quotes.
std::string quote(const std::string& word) {
    const bool safe =
        !word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                "0123456789-_./=:,+@%") == std::string::npos;
    if (safe) return word;
    std::string q = "'";
    for (char ch : word)
        q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}

std::string join(const std::vector<std::string>& words) {
    std::string s;
    for (const std::string& w : words) {
        if (!s.empty()) s += ' ';
        s += quote(w);
    }
    return s;
}

/// slam-run's words without the options this command sets (both "--opt V" and "--opt=V" forms).
std::vector<std::string> without_range(const std::vector<std::string>& words) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string& w = words[i];
        if (w == "--from-frame" || w == "--max-frames") {
            ++i;
            continue;
        }
        if (w.rfind("--from-frame=", 0) == 0 || w.rfind("--max-frames=", 0) == 0) continue;
        out.push_back(w);
    }
    return out;
}

} // namespace

void restart_commands(const RunData& run, Window& w) {
    const std::vector<std::string> range = {"--from-frame", std::to_string(w.first), "--max-frames",
                                            std::to_string(w.last - w.first + 1)};
    std::vector<std::string> upstream;
    std::vector<std::string> slam_run;
    for (const auto& stage : run.stages) {
        if (stage.empty()) continue;
        if (stage[0] == "slam-run") {
            slam_run = without_range(stage);
            break;
        }
        upstream.push_back(join(stage));
    }
    if (slam_run.empty()) slam_run = {"slam-run", run.algorithm.empty() ? "ALGO" : run.algorithm};
    slam_run.insert(slam_run.end(), range.begin(), range.end());
    w.replay = join(slam_run);
    w.pipeline.clear();
    for (const std::string& s : upstream)
        w.pipeline += s + " | ";
    w.pipeline += w.replay;
}

} // namespace slamfuse::diagnose
