#include "run/protocol.hpp"

#include <doctest/doctest.h>
#include <stdexcept>

using namespace slamfuse;

TEST_CASE("protocol: a request carries the algorithm and its parameters") {
    const stream::StreamInfo info =
        run::encode_request({.algorithm = "gt", .params = {{"final", "true"}, {"x", "1"}}});
    CHECK(info.extra.at("slamfuse.adapter-protocol") == "1");
    CHECK(info.extra.at("param.final") == "true");
    const run::Request back = run::decode_request(info);
    CHECK(back.algorithm == "gt");
    CHECK(back.params == std::map<std::string, std::string>{{"final", "true"}, {"x", "1"}});
}

TEST_CASE("protocol: a request tells the adapter which stream it is fed (dataset, sequence, extra keys)") {
    run::Request request{.algorithm = "kiss-icp"};
    request.source = {.dataset = "kitti",
                      .sequence = "2011_09_26_drive_0005_sync",
                      .source = "/data/kitti",
                      .extra = {{"layout", "raw"}, {"source.tricky", "x"}}};
    const stream::StreamInfo info = run::encode_request(request);
    CHECK(info.extra.at("source.dataset") == "kitti");
    CHECK(info.extra.at("source.extra.layout") == "raw");
    const run::Request back = run::decode_request(info);
    CHECK(back.source == request.source);
    CHECK(back.params.empty()); // no source key is read as a parameter
}

TEST_CASE("protocol: a hello carries the algorithm and the kinds it consumes") {
    const run::Hello hello{.algorithm = "null",
                           .consumes = {stream::SensorKind::Camera, stream::SensorKind::Lidar}};
    const stream::StreamInfo info = run::encode_hello(hello);
    CHECK(info.extra.at("slamfuse.consumes") == "camera,lidar");
    const run::Hello back = run::decode_hello(info);
    CHECK(back.algorithm == "null");
    CHECK(back.consumes == hello.consumes);
}

TEST_CASE("protocol: other versions, missing keys and the wrong role are refused clearly") {
    stream::StreamInfo info = run::encode_hello({.algorithm = "gt"});
    info.extra[run::kProtocolKey].assign(1, '2'); // (assign: GCC 12 warns falsely on = "2")
    CHECK_THROWS_WITH(run::decode_hello(info),
                      "the adapter speaks adapter protocol version 2, this build speaks 1");
    info.extra.erase("slamfuse.adapter-protocol");
    CHECK_THROWS_WITH(run::decode_hello(info),
                      doctest::Contains("does not speak the slamfuse adapter protocol"));
    // A program that echoes its input (cat) sends our own request back: not an adapter.
    CHECK_THROWS_WITH(run::decode_hello(run::encode_request({.algorithm = "gt"})),
                      "the adapter is not a slamfuse adapter (it answered as 'driver')");
    CHECK_THROWS_WITH(run::decode_request(run::encode_hello({.algorithm = "gt"})),
                      doctest::Contains("not a slamfuse driver"));
}

TEST_CASE("protocol: a malformed token or pid is refused, not read as 0 or a wrapped number") {
    // Found reading the decoders beside fuzz_protocol: strtoull and atol took any text ("zz" as token 0).
    stream::StreamInfo request = run::encode_request({.shm_path = "/tmp/x.shm", .shm_token = 0xc0ffee});
    CHECK(run::decode_request(request).shm_token == 0xc0ffee);
    for (const char* bad :
         {"zz", "00c0ffee", "-0000000000000001", "0x00000000c0ffee", "00000000c0ffee00ff"}) {
        request.extra[run::kShmTokenKey] = bad;
        CHECK_THROWS_WITH_AS(
            run::decode_request(request),
            ("slam-run's shared-memory token '" + std::string(bad) + "' is not 16 hex digits").c_str(),
            std::runtime_error);
    }
    stream::StreamInfo hello = run::encode_hello({.algorithm = "gt", .pid = 4242});
    CHECK(run::decode_hello(hello).pid == 4242);
    for (const char* bad : {"", "12ab", "-5", "0", "99999999999999999999999"}) {
        hello.extra[run::kPidKey] = bad;
        CHECK_THROWS_WITH_AS(
            run::decode_hello(hello),
            ("the adapter's pid '" + std::string(bad) + "' is not a positive number").c_str(),
            std::runtime_error);
    }
}
