// run-bench: the baseline of `make bench-run`: calls a built-in algorithm directly on every record of a
// stream file it consumes (no slam-run, no output), and prints the frames and the nanoseconds of wall and
// of process CPU time spent in those calls, in total.
#include "algorithm/registry.hpp"
#include "cli/cli.hpp"
#include "run/clock.hpp"
#include "stream/reader.hpp"

#include <cstdio>
#include <fcntl.h>
#include <set>

using namespace slamfuse;

int main(int argc, char** argv) {
    return cli::run("run-bench", [&]() -> int {
        if (argc != 3) throw UsageError("usage: run-bench ALGO STREAM_FILE");
        const algorithm::AlgorithmInfo& info = algorithm::require_algorithm(argv[1]);
        auto instance = algorithm::make_algorithm(info, {});
        stream::Reader reader(::open(argv[2], O_RDONLY));
        std::set<std::uint64_t> frames;
        bool begun = false;
        stream::Timing total{};
        while (const stream::Record* r = reader.next()) {
            if (!stream::is_sensor_data(r->header.type) ||
                !algorithm::consumes(info, reader.sensor(r->header.sensor_id).kind))
                continue;
            if (!begun) {
                std::map<std::uint16_t, stream::SensorInfo> sensors;
                for (const auto& [id, s] : reader.sensors())
                    if (algorithm::consumes(info, s.kind)) sensors.emplace(id, s);
                instance->init(sensors);
                begun = true;
            }
            stream::prefault(r->payload);
            const run::Stopwatch watch;
            instance->process(*r);
            run::accumulate(total, watch.elapsed());
            frames.insert(r->header.frame_id);
        }
        std::printf("%zu %lld %lld\n", frames.size(), static_cast<long long>(total.wall_ns),
                    static_cast<long long>(total.cpu_ns));
        return 0;
    });
}
