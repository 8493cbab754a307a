// fault-adapter: a test adapter whose algorithm echoes ground truth like gt, then fails on purpose at
// frame `at` in the way `mode` says (segv, exit, hang, throw). `--speak-version N` answers the handshake
// with another protocol version; `--not-a-stream` answers with text.
#include "cli/cli.hpp"
#include "run/adapter.hpp"
#include "run/protocol.hpp"
#include "run/registry.hpp"
#include "stream/writer.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

using namespace slamfuse;

namespace {

class Fault final : public run::Algorithm {
  public:
    Fault(std::string mode, long long at) : mode_(std::move(mode)), at_(static_cast<std::uint64_t>(at)) {}
    void init(const std::map<std::uint16_t, stream::SensorInfo>&) override {}
    run::Output process(const stream::Record& record) override {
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
        return {stream::decode<stream::PoseRecord>(record).pose, {}};
    }

  private:
    std::string mode_;
    std::uint64_t at_;
};

SLAMFUSE_REGISTER_ALGORITHM(run::AlgorithmInfo{
    .name = "fault",
    .summary = "gt that fails on purpose",
    .sensors = {{stream::SensorKind::GroundTruth, true, "ground truth"}},
    .params = {{"mode", "none", "segv, exit, hang or throw"}, {"at", "2", "frame to fail at"}},
    .make = [](const run::Params& p) { return std::make_unique<Fault>(p.text("mode"), p.integer("at")); },
});

} // namespace

int main(int argc, char** argv) {
    return cli::run("fault-adapter", [&]() -> int {
        if (argc == 3 && std::strcmp(argv[1], "--speak-version") == 0) {
            stream::Writer out(1);
            stream::StreamInfo hello = run::encode_hello({"fault", {stream::SensorKind::GroundTruth}});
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
        return run::serve(0, 1, "fault");
    });
}
