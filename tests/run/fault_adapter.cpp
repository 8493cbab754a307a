// fault-adapter: a test adapter whose algorithm echoes ground truth like gt, then fails on purpose at
// frame `at` in the way `mode` says (segv, exit, hang, throw), or in its set-up, before it is ready
// (setup-throw, setup-hang: as a missing model file or a slow one would); it also takes camera images (so
// that they travel through shared memory). `fault-adapter digest` serves instead an algorithm whose pose for
// each image is its payload's FNV-1a hash (t = low 32 bits, high 32 bits, size): what the adapter was handed.
// `--speak-version N` answers the handshake with another protocol version; `--not-a-stream` answers with
// text.
#include "algorithm/registry.hpp"
#include "cli/cli.hpp"
#include "run/adapter.hpp"
#include "run/protocol.hpp"
#include "stream/writer.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

using namespace slamfuse;

namespace {

class Fault final : public algorithm::Algorithm {
  public:
    Fault(std::string mode, long long at) : mode_(std::move(mode)), at_(static_cast<std::uint64_t>(at)) {}
    void init(const std::map<std::uint16_t, stream::SensorInfo>&) override {}
    algorithm::Output process(const stream::Record& record) override {
        if (record.header.frame_id == at_) {
            if (mode_ == "segv") {
                std::signal(SIGSEGV, SIG_DFL); // a real crash, also under a sanitizer's handler
                std::raise(SIGSEGV);
            }
            if (mode_ == "exit") std::_Exit(7);
            if (mode_ == "hang")
                for (;;)
                    pause();
            if (mode_ == "throw") throw std::runtime_error("lost its map");
        }
        if (record.type() != stream::RecordType::GroundTruthPose) return {};
        return {stream::decode<stream::PoseRecord>(record).pose, {}};
    }

  private:
    std::string mode_;
    std::uint64_t at_;
};

struct FaultConfig {
    std::string mode = "none";
    int at = 2;
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<FaultConfig>(
    "fault", "gt that fails on purpose",
    {{stream::SensorKind::GroundTruth, true, "ground truth"},
     {stream::SensorKind::Camera, false, "images, unused"}},
    algorithm::ParamTable<FaultConfig>()
        .choice<std::string>("mode", &FaultConfig::mode,
                             {{"none", "none"},
                              {"segv", "segv"},
                              {"exit", "exit"},
                              {"hang", "hang"},
                              {"throw", "throw"},
                              {"setup-throw", "setup-throw"},
                              {"setup-hang", "setup-hang"}},
                             "segv, exit, hang, throw, setup-throw or setup-hang")
        .integer("at", &FaultConfig::at, algorithm::at_least(0), "frame to fail at"),
    [](const FaultConfig& c) {
        if (c.mode == "setup-throw") throw std::runtime_error("cannot open its vocabulary ORBvoc.txt");
        if (c.mode == "setup-hang")
            for (;;)
                pause();
        return std::make_unique<Fault>(c.mode, c.at);
    }));

class Digest final : public algorithm::Algorithm {
  public:
    void init(const std::map<std::uint16_t, stream::SensorInfo>&) override {}
    algorithm::Output process(const stream::Record& record) override {
        std::uint64_t h = 14695981039346656037ull; // FNV-1a 64
        for (std::byte b : record.payload)
            h = (h ^ static_cast<std::uint64_t>(b)) * 1099511628211ull;
        stream::Pose pose;
        pose.t = {double(h & 0xFFFFFFFFu), double(h >> 32), double(record.payload.size())};
        return {pose, {}};
    }
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::AlgorithmInfo{
    .name = "digest",
    .summary = "the hash of every image it is handed",
    .sensors = {{stream::SensorKind::Camera, true, "images"}},
    .params = {},
    .make = [](const algorithm::ParamValues&) { return std::make_unique<Digest>(); },
});

} // namespace

int main(int argc, char** argv) {
    return cli::run("fault-adapter", [&]() -> int {
        if (argc == 3 && std::strcmp(argv[1], "--speak-version") == 0) {
            stream::Writer out(1);
            stream::StreamInfo hello =
                run::encode_hello({.algorithm = "fault", .consumes = {stream::SensorKind::GroundTruth}});
            hello.extra[run::kProtocolKey] = argv[2];
            out.write(hello);
            out.flush();
            char buf[4096];
            while (::read(0, buf, sizeof buf) > 0) {
            }
            return 2;
        }
        if (argc == 2 && std::strcmp(argv[1], "--not-a-stream") == 0) {
            std::puts("hello, I am not an adapter");
            return 0;
        }
        return run::serve(0, 1, argc == 2 ? argv[1] : "fault");
    });
}
