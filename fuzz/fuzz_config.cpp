// libFuzzer target: the slam-fuzz config parser (docs/fuzz-config.md), both formats: the native
// slamfuse.fuzz/1 one and SLAMFuse's `frames` one (lib/fuzz/slamfuse_format.*), as slam-fuzz reads a file
// (load_config). Any text ends in a Config or a ConfigError; anything else is a finding.
#include "fuzz/config.hpp"
#include "memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const slamfuse::fuzzing::MemoryFile file(data, size);
    if (!file.ok()) return 0;
    try {
        const slamfuse::fuzz::Config config = slamfuse::fuzz::load_config(file.path());
        for (const auto& rule : config.rules)
            for (const auto& p : rule.perturb)
                for (const auto& [name, param] : p.params)
                    (void)param.at(0, 0.5); // the values a stage would ask for
    } catch (const slamfuse::fuzz::ConfigError&) {
    }
    return 0;
}
