#include "run/protocol.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace slamfuse::run {

namespace {

stream::StreamInfo base_info(const std::string& source, const std::string& role) {
    stream::StreamInfo info;
    info.dataset = "slamfuse-adapter";
    info.source = source;
    info.extra[kProtocolKey] = std::to_string(kProtocolVersion);
    info.extra[kRoleKey] = role;
    return info;
}

void check_version(const stream::StreamInfo& info, const std::string& peer, const std::string& role) {
    const auto it = info.extra.find(kProtocolKey);
    if (it == info.extra.end())
        throw std::runtime_error(peer + " does not speak the slamfuse adapter protocol (no '" +
                                 std::string(kProtocolKey) + "' in its stream info)");
    if (it->second != std::to_string(kProtocolVersion))
        throw std::runtime_error(peer + " speaks adapter protocol version " + it->second +
                                 ", this build speaks " + std::to_string(kProtocolVersion));
    const auto r = info.extra.find(kRoleKey);
    if (r == info.extra.end() || r->second != role)
        throw std::runtime_error(peer + " is not a slamfuse " + role + " (it answered as '" +
                                 (r == info.extra.end() ? std::string("nothing") : r->second) + "')");
}

/// The request's shared-memory token: exactly 16 hex digits, as encode_request writes it.
std::uint64_t parse_token(const std::string& text) {
    std::uint64_t token = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, token, 16);
    if (text.size() != 16 || ec != std::errc() || ptr != end)
        throw std::runtime_error("slam-run's shared-memory token '" + text + "' is not 16 hex digits");
    return token;
}

/// The hello's pid: a positive decimal number.
long parse_pid(const std::string& text) {
    long pid = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, pid);
    if (ec != std::errc() || ptr != end || pid <= 0)
        throw std::runtime_error("the adapter's pid '" + text + "' is not a positive number");
    return pid;
}

} // namespace

stream::StreamInfo encode_request(const Request& request) {
    stream::StreamInfo info = base_info("slam-run", "driver");
    if (!request.algorithm.empty()) info.extra[kAlgorithmKey] = request.algorithm;
    for (const auto& [key, value] : request.params)
        info.extra[kParamPrefix + key] = value;
    if (!request.shm_path.empty()) {
        char token[17];
        std::snprintf(token, sizeof token, "%016llx", static_cast<unsigned long long>(request.shm_token));
        info.extra[kShmPathKey] = request.shm_path;
        info.extra[kShmTokenKey] = token;
    }
    if (!request.fifo_down.empty()) {
        info.extra[kFifoDownKey] = request.fifo_down;
        info.extra[kFifoUpKey] = request.fifo_up;
    }
    const std::string source = kSourcePrefix;
    info.extra[source + "dataset"] = request.source.dataset;
    info.extra[source + "sequence"] = request.source.sequence;
    info.extra[source + "path"] = request.source.source;
    for (const auto& [key, value] : request.source.extra)
        info.extra[source + "extra." + key] = value;
    return info;
}

stream::StreamInfo encode_hello(const Hello& hello) {
    stream::StreamInfo info = base_info("slam-adapter", "adapter");
    info.extra[kAlgorithmKey] = hello.algorithm;
    std::string kinds;
    for (stream::SensorKind kind : hello.consumes) {
        if (!kinds.empty()) kinds += ',';
        kinds += stream::to_string(kind);
    }
    info.extra[kConsumesKey] = kinds;
    if (hello.shm) info.extra[kShmKey] = "mapped";
    if (!hello.shm_error.empty()) {
        info.extra[kShmKey] = "refused";
        info.extra[kShmErrorKey] = hello.shm_error;
    }
    if (hello.pid > 0) info.extra[kPidKey] = std::to_string(hello.pid);
    if (hello.fifo) info.extra[kFifoKey] = "open";
    return info;
}

Request decode_request(const stream::StreamInfo& info) {
    check_version(info, "slam-run", "driver");
    Request request;
    if (const auto it = info.extra.find(kAlgorithmKey); it != info.extra.end())
        request.algorithm = it->second;
    const std::string prefix = kParamPrefix;
    for (const auto& [key, value] : info.extra)
        if (key.starts_with(prefix)) request.params[key.substr(prefix.size())] = value;
    if (const auto it = info.extra.find(kShmPathKey); it != info.extra.end()) {
        request.shm_path = it->second;
        const auto token = info.extra.find(kShmTokenKey);
        if (token == info.extra.end())
            throw std::runtime_error("slam-run named a shared-memory file but no token");
        request.shm_token = parse_token(token->second);
    }
    const auto down = info.extra.find(kFifoDownKey), up = info.extra.find(kFifoUpKey);
    if ((down == info.extra.end()) != (up == info.extra.end()))
        throw std::runtime_error("slam-run named only one of the two FIFOs");
    if (down != info.extra.end()) {
        request.fifo_down = down->second;
        request.fifo_up = up->second;
    }
    const std::string source = kSourcePrefix, extra = source + "extra.";
    for (const auto& [key, value] : info.extra) {
        if (key.starts_with(extra))
            request.source.extra[key.substr(extra.size())] = value;
        else if (key == source + "dataset")
            request.source.dataset = value;
        else if (key == source + "sequence")
            request.source.sequence = value;
        else if (key == source + "path")
            request.source.source = value;
    }
    return request;
}

Hello decode_hello(const stream::StreamInfo& info) {
    check_version(info, "the adapter", "adapter");
    Hello hello;
    if (const auto it = info.extra.find(kAlgorithmKey); it != info.extra.end()) hello.algorithm = it->second;
    if (const auto it = info.extra.find(kConsumesKey); it != info.extra.end()) {
        std::istringstream kinds(it->second);
        for (std::string kind; std::getline(kinds, kind, ',');) {
            try {
                hello.consumes.push_back(stream::sensor_kind_from_string(kind));
            } catch (const std::invalid_argument&) {
                throw std::runtime_error("the adapter wants an unknown sensor kind '" + kind + "'");
            }
        }
    }
    if (const auto it = info.extra.find(kShmKey); it != info.extra.end()) hello.shm = it->second == "mapped";
    if (const auto it = info.extra.find(kShmErrorKey); it != info.extra.end()) hello.shm_error = it->second;
    if (const auto it = info.extra.find(kPidKey); it != info.extra.end()) hello.pid = parse_pid(it->second);
    if (const auto it = info.extra.find(kFifoKey); it != info.extra.end()) hello.fifo = it->second == "open";
    return hello;
}

} // namespace slamfuse::run
