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
// request: the input stream's description: source.dataset, source.sequence, source.path, source.extra.KEY
inline constexpr const char* kSourcePrefix = "source.";
inline constexpr const char* kShmPathKey = "slamfuse.shm.path";   // request: the file, as the adapter sees it
inline constexpr const char* kShmTokenKey = "slamfuse.shm.token"; // request: its token, 16 hex digits
inline constexpr const char* kShmKey = "slamfuse.shm";            // hello: "mapped" or "refused"
inline constexpr const char* kShmErrorKey = "slamfuse.shm.error"; // hello: why it refused
inline constexpr const char* kPidKey = "slamfuse.pid";            // hello: the adapter's pid, as it sees it
inline constexpr const char* kFifoDownKey = "slamfuse.fifo.down"; // request: slam-run -> adapter FIFO
inline constexpr const char* kFifoUpKey = "slamfuse.fifo.up";     // request: adapter -> slam-run FIFO
inline constexpr const char* kFifoKey = "slamfuse.fifo";          // hello: "open" (it switches to them)
/// The adapter's estimate sensor in its own output stream.
inline constexpr std::uint16_t kAdapterEstimateId = 0;

/// slam-run -> adapter: which algorithm (empty: the adapter's own choice) with which parameters.
struct Request {
    std::string algorithm{};
    std::map<std::string, std::string> params{};
    std::string shm_path{}; // empty: payloads on the pipe only
    std::uint64_t shm_token = 0;
    // Named pipes in the shared folder (as the adapter sees them) for the rest of the session, beside the
    // shared memory: a `docker exec` session then carries no record, only the adapter's lifetime.
    std::string fifo_down{}, fifo_up{};
    stream::StreamInfo source{}; // the input stream's description (its dataset, sequence and extra keys)
};
/// adapter -> slam-run: the algorithm it serves and the sensor kinds it wants.
struct Hello {
    std::string algorithm{};
    std::vector<stream::SensorKind> consumes{};
    bool shm = false;        // it mapped the request's shared-memory file
    std::string shm_error{}; // why not, when one was offered
    long pid = 0;            // 0: not told
    bool fifo = false;       // after its ready marker it ends its stdout stream and goes on in the FIFOs
};

stream::StreamInfo encode_request(const Request& request);
stream::StreamInfo encode_hello(const Hello& hello);
/// Both throw std::runtime_error with a clear message on a missing or different protocol version.
Request decode_request(const stream::StreamInfo& info);
Hello decode_hello(const stream::StreamInfo& info);

} // namespace slamfuse::run
