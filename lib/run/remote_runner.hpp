#pragma once
// An algorithm in a child process that speaks the adapter protocol (docs/adapter-protocol.md): a local
// program (--exec) or `docker exec -i` into a container. A reader thread drains the adapter's output
// while this thread writes to it, so no frame size can deadlock the pipes; a watchdog kills an adapter
// that does not answer a frame within the timeout.
#include "run/runner.hpp"
#include "run/shm.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace slamfuse::run {

/// How payloads travel: shared memory when the adapter maps the file (else the pipe), the pipe only, or
/// shared memory required (a failure to map it is an error).
enum class Transport { Auto, Pipe, Shm };

struct ShmOptions {
    Transport transport = Transport::Auto;
    std::string host_dir;    // where slam-run creates the file; empty: no shared memory
    std::string adapter_dir; // the same folder as the adapter sees it (inside a container); empty: host_dir
    std::function<void(const std::string&)> note; // told when Auto falls back to the pipe; empty: silent
    bool fifo = true;                             // offer the FIFO channel beside the shared memory
    ShmConfig config;
};

struct RemoteOptions {
    std::vector<std::string> command;          // argv of the adapter (e.g. docker exec -i NAME slam-adapter)
    std::string algorithm;                     // asked of the adapter; empty: the adapter's own
    std::map<std::string, std::string> params; // passed through; the adapter checks them
    double frame_timeout_s = 0;                // 0: wait forever
    double start_timeout_s = 60;               // the handshake and the algorithm's set-up; 0: forever
    std::string label;                         // how messages name the adapter
    stream::StreamInfo source;                 // the input stream's description, told to the adapter
    bool in_container = false;                 // `command` is `docker exec`: its status 128 + N is signal N
    ShmOptions shm;
};

/// Starts the adapter and completes the handshake. Throws Failure(kCannotStart) with a clear message
/// when the program cannot run, ends or does not answer within the start timeout before it is ready (its
/// exit status or signal and the last lines of its stderr), is not an adapter, or speaks another protocol
/// version; Failure(kUsage) when it refuses the algorithm or a parameter, Failure(kAlgorithmFailed) when
/// the algorithm's set-up fails in it.
std::unique_ptr<Runner> make_remote_runner(const RemoteOptions& options);

} // namespace slamfuse::run
