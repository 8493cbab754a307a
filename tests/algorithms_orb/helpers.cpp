#include "helpers.hpp"

#include "rewrite.hpp"
#include "support.hpp"

#include "stream/writer.hpp"

#include <doctest/doctest.h>
#include <fstream>
#include <set>

namespace slamfuse::test::orb {

const std::string& converted(const std::string& args) {
    static std::map<std::string, std::string> files;
    auto it = files.find(args);
    if (it != files.end()) return it->second;
    const std::string path = temp_dir() + "/converted" + std::to_string(files.size()) + ".slam";
    const Run r = sh(bin("slam-convert") + " " + args + " > '" + path + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return files.emplace(args, path).first->second;
}

std::string run_orb(const std::string& in, const std::string& params) {
    static int n = 0;
    const std::string out = temp_dir() + "/orb" + std::to_string(n++) + ".slam";
    const Run r = sh(bin("slam-run") + " orb " + params + " < '" + in + "' > '" + out + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return out;
}

std::string fuzz_stream(const std::string& in, const std::string& config_json, const std::string& base) {
    std::ofstream(base + ".json") << config_json;
    const Run r = sh(bin("slam-fuzz") + " -c '" + base + ".json' < '" + in + "' > '" + base + ".slam'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return base + ".slam";
}

nlohmann::json evaluate(const std::string& run_output, const std::string& options) {
    const Run r = sh(bin("slam-eval") + " --json --no-fail-events " + options + " < '" + run_output + "'");
    REQUIRE_MESSAGE(r.exit_code == 0, r.err);
    return nlohmann::json::parse(r.out);
}

double ate(const nlohmann::json& j) {
    return j["ape"]["trans"]["rmse"].get<double>();
}

void rewrite_sensors(const std::string& in, const std::string& out,
                     const std::function<void(stream::SensorInfo&)>& edit) {
    rewrite_stream(in, out, [&](const stream::Record& r, stream::Writer& writer) {
        if (r.type() != stream::RecordType::SensorInfo) return false;
        stream::SensorInfo info = stream::decode<stream::SensorInfo>(r);
        edit(info);
        writer.write(info);
        return true;
    });
}

} // namespace slamfuse::test::orb
