#pragma once
// The adapter protocol's handshake (docs/adapter-protocol.md). Both directions are ordinary slamfuse
// streams; the handshake rides in each side's stream info record, as `extra` keys.
#include "stream/records.hpp"

#include <map>
#include <string>
#include <vector>

namespace slamfuse::run {

inline constexpr int kProtocolVersion = 1;
inline constexpr const char* kProtocolKey = "slamfuse.adapter-protocol"; // "1"
inline constexpr const char* kRoleKey = "slamfuse.role";                 // "driver" or "adapter"
inline constexpr const char* kAlgorithmKey = "slamfuse.algorithm";
inline constexpr const char* kConsumesKey = "slamfuse.consumes"; // "camera,depth"
inline constexpr const char* kParamPrefix = "param.";
/// The adapter's estimate sensor in its own output stream.
inline constexpr std::uint16_t kAdapterEstimateId = 0;

/// slam-run -> adapter: which algorithm (empty: the adapter's own choice) with which parameters.
struct Request {
    std::string algorithm;
    std::map<std::string, std::string> params;
};
/// adapter -> slam-run: the algorithm it serves and the sensor kinds it wants.
struct Hello {
    std::string algorithm;
    std::vector<stream::SensorKind> consumes;
};

stream::StreamInfo encode_request(const Request& request);
stream::StreamInfo encode_hello(const Hello& hello);
/// Both throw std::runtime_error with a clear message on a missing or different protocol version.
Request decode_request(const stream::StreamInfo& info);
Hello decode_hello(const stream::StreamInfo& info);

} // namespace slamfuse::run
