#pragma once
// Shared by the injected-failure tests (real tools, real algorithms).
#include "support_diag.hpp"

namespace slamfuse::test {

/// Does any window of a diagnosis overlap frames [a, b]?
inline bool some_window_overlaps(const nlohmann::json& j, int a, int b) {
    for (const auto& w : j["windows"])
        if (w["first_frame"].get<int>() <= b && w["last_frame"].get<int>() >= a) return true;
    return false;
}

/// slam-convert CONVERT_ARGS | slam-fuzz (FUZZ_CONFIG) | slam-run ALGO | slam-eval | slam-diagnose, in
/// a fresh folder; the diagnosis is DIR/diag/diagnosis.json.
struct InjectedRun {
    std::string dir;
    Run run;
    nlohmann::json diagnosis;
    InjectedRun(const std::string& convert_args, const std::string& fuzz_config,
                const std::string& algorithm) {
        dir = temp_dir();
        std::ofstream(dir + "/fuzz.json") << fuzz_config;
        run = sh(bin("slam-convert") + " " + convert_args + " | " + bin("slam-fuzz") + " -c " + dir +
                 "/fuzz.json | " + bin("slam-run") + " " + algorithm + " | " + bin("slam-eval") +
                 " --emit-stream " + dir + "/enriched.slf > /dev/null && " + bin("slam-diagnose") + " -i " +
                 dir + "/enriched.slf -o " + dir + "/diag");
        if (run.exit_code == 0) diagnosis = json_of(dir + "/diag/diagnosis.json");
    }
};

} // namespace slamfuse::test
