#pragma once
// Shared by the diagnose tests: running slam-diagnose and reading what it wrote.
#include "enriched_stream.hpp"
#include "support.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace slamfuse::test {

inline std::string text_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline nlohmann::json json_of(const std::string& path) {
    return nlohmann::json::parse(text_of(path));
}

/// A folder holding the injected-failure stream and its diagnosis (slam-diagnose --ape 0.3 --window 3).
struct Diagnosed {
    std::string dir, stream, out;
    Run run;
    nlohmann::json json;
    explicit Diagnosed(const InjectedFailure& spec = {},
                       const std::string& options = "--ape 0.3 --window 3") {
        dir = temp_dir();
        stream = dir + "/injected.slf";
        out = dir + "/diag";
        write_injected_stream(stream, spec);
        run = sh(bin("slam-diagnose") + " -i " + stream + " -o " + out + " " + options);
        if (run.exit_code == 0) json = json_of(out + "/diagnosis.json");
    }
};

} // namespace slamfuse::test
