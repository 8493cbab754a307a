// stream-fixture: sample streams for end-to-end tests and benchmarks, and a plain forwarder.
#include "cli/options.hpp"
#include "sample_streams.hpp"
#include "stream/reader.hpp"
#include "stream/stage.hpp"
#include "stream/writer.hpp"

#include <chrono>
#include <cstdio>
#include <unistd.h>

using namespace slamfuse;

int main(int argc, char** argv) {
    return cli::run("stream-fixture", [&]() -> int {
        auto app_ptr = cli::make_app("Test fixture: write sample streams, forward or scan a stream.");
        CLI::App& app = *app_ptr;
        app.require_subcommand(1);
        test::SampleSpec spec;
        bool no_end = false, no_crc = false, no_mmap = false;
        cli::StreamOptions io;
        auto* make = app.add_subcommand("make", "write a sample stream to stdout");
        make->add_option("--frames", spec.frames);
        make->add_option("--width", spec.width);
        make->add_option("--height", spec.height);
        make->add_option("--points", spec.points);
        bool no_depth = false;
        make->add_flag("--no-depth", no_depth, "write no depth images");
        make->add_flag("--no-end", no_end, "leave out the end record (a truncated stream)");
        make->add_flag("--no-crc", no_crc, "write no payload CRCs");
        auto* forward = app.add_subcommand("forward", "read a stream and forward it unchanged");
        forward->add_flag("--no-mmap", no_mmap, "read through the block path even from a file");
        auto* scan = app.add_subcommand("scan", "read every record header; print records and bytes");
        scan->add_flag("--no-mmap", no_mmap, "read through the block path even from a file");
        for (auto* sub : {make, forward, scan})
            sub->add_flag("--force", io.force);

        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        stream::ReaderOptions ro;
        ro.allow_mmap = !no_mmap;
        if (*make) {
            const cli::Output output("-", io.force);
            stream::Writer w(output.fd(), {.payload_crc = !no_crc});
            spec.depth = !no_depth;
            test::write_sample(w, spec, !no_end);
        } else if (*forward) {
            stream::Reader r(cli::open_input("-", io.force), ro);
            const cli::Output output("-", io.force);
            stream::Writer w(output.fd());
            stream::StageOutput out(w, cli::provenance(argc, argv));
            stream::forward_all(r, out);
        } else if (*scan) {
            // Timed inside the process, from opening the input to its end record, without process start-up.
            const auto start = std::chrono::steady_clock::now();
            stream::Reader r(cli::open_input("-", io.force), ro);
            std::uint64_t payload = 0;
            while (const auto* rec = r.next())
                payload += rec->header.payload_size;
            const double seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::printf("%llu records %llu payload bytes %llu stream bytes in %.6f s\n",
                        static_cast<unsigned long long>(r.records_read()),
                        static_cast<unsigned long long>(payload),
                        static_cast<unsigned long long>(r.good_bytes()), seconds);
        }
        return kOk;
    });
}
